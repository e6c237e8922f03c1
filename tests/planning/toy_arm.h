// A 3-joint arm in front of a wall, as inline MJCF, for the planning tests. Joint 1 turns about z, joints 2-3
// pitch about y; at q = 0 the arm points along +x into the wall (x 0.45..0.55, y +-0.3, z 0..1).
#pragma once

#include <Eigen/Core>
#include <cstring>
#include <memory>
#include <mujoco/mujoco.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace planning_test {

inline const char* kToyArmXml = R"(
<mujoco>
  <compiler autolimits="true"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <geom name="wall" type="box" pos="0.5 0 0.5" size="0.05 0.3 0.5"/>
    <body name="base" pos="0 0 0.1">
      <geom type="cylinder" size="0.05 0.05"/>
      <body name="link1" pos="0 0 0.05">
        <joint name="j1" type="hinge" axis="0 0 1" range="-3 3"/>
        <geom type="capsule" fromto="0 0 0.04 0 0 0.3" size="0.03"/>
        <body name="link2" pos="0 0 0.3">
          <joint name="j2" type="hinge" axis="0 1 0" range="-2 2"/>
          <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03"/>
          <body name="link3" pos="0.3 0 0">
            <joint name="j3" type="hinge" axis="0 1 0" range="-2 2"/>
            <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.025"/>
            <body name="hand" pos="0.27 0 0">
              <geom type="box" size="0.02 0.04 0.02"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="ball" pos="1 1 0.05">
      <freejoint/>
      <geom type="sphere" size="0.03"/>
    </body>
  </worldbody>
</mujoco>)";

// Owns a compiled toy model and one data.
struct ToyArm {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::vector<int> arm_qpos_adr;
  ToyArm() {
    char error[512] = "";
    auto vfs = std::make_unique<mjVFS>();  // about 2 MB: keep it off the stack
    mj_defaultVFS(vfs.get());
    const std::string xml(kToyArmXml);
    mj_makeEmptyFileVFS(vfs.get(), "toy.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "toy.xml")], xml.data(), xml.size());
    model = mj_loadXML("toy.xml", vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
    if (!model) throw std::runtime_error(std::string("toy arm: ") + error);
    data = mj_makeData(model);
    for (const char* j : {"j1", "j2", "j3"}) arm_qpos_adr.push_back(model->jnt_qposadr[mj_name2id(model, mjOBJ_JOINT, j)]);
    mj_forward(model, data);
  }
  ~ToyArm() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
  void Set(const Eigen::Vector3d& q) {
    for (int i = 0; i < 3; ++i) data->qpos[arm_qpos_adr[i]] = q[i];
    mj_forward(model, data);
  }
};

// Surface points of the wall (its four vertical faces and top) and of the floor near the arm, spacing `step` m.
inline std::vector<Eigen::Vector3d> ToySceneCloud(double step) {
  std::vector<Eigen::Vector3d> pts;
  for (double y = -0.3; y <= 0.3 + 1e-9; y += step)
    for (double z = 0; z <= 1.0 + 1e-9; z += step) {
      pts.emplace_back(0.45, y, z);
      pts.emplace_back(0.55, y, z);
    }
  for (double x = 0.45; x <= 0.55 + 1e-9; x += step)
    for (double z = 0; z <= 1.0 + 1e-9; z += step) {
      pts.emplace_back(x, -0.3, z);
      pts.emplace_back(x, 0.3, z);
    }
  for (double x = 0.45; x <= 0.55 + 1e-9; x += step)
    for (double y = -0.3; y <= 0.3 + 1e-9; y += step) pts.emplace_back(x, y, 1.0);
  for (double x = -1.0; x <= 1.0 + 1e-9; x += 2 * step)
    for (double y = -1.0; y <= 1.0 + 1e-9; y += 2 * step) pts.emplace_back(x, y, 0.0);
  return pts;
}

}  // namespace planning_test

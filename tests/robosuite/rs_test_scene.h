// A robosuite task compiled without the robot: the task's scene plus a mocap "hand" that carries a grip site
// and two finger pads, so success tests and reward terms can be checked at hand-set states.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>

#include "envs/robosuite/robosuite_tasks.h"
#include "envs/robosuite/rs_common.h"

namespace envs::robosuite::testing {

class TestScene {
 public:
  explicit TestScene(const std::string& task_name) : task_(MakeRobosuiteTask(task_name)) {
    const std::string xml = "<mujoco><compiler angle=\"radian\" autolimits=\"true\"/><option timestep=\"0.002\"/><worldbody>\n" +
                            task_->SceneXml() + HandXml() + "</worldbody></mujoco>";
    char error[1000] = "";
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(xml.size()));
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[vfs.nfile - 1]));
    model_ = mj_loadXML("scene.xml", &vfs, error, sizeof(error));
    mj_deleteVFS(&vfs);
    if (!model_) throw std::runtime_error(task_name + ": scene does not compile: " + error);
    data_ = mj_makeData(model_);
    info_ = task_->Info();
    task_->Bind(model_, &info_);
    hand_mocap_ = model_->body_mocapid[mj_name2id(model_, mjOBJ_BODY, "test_hand")];
    MoveHand({0, 0, 1.6});
  }
  ~TestScene() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  TestScene(const TestScene&) = delete;
  TestScene& operator=(const TestScene&) = delete;

  // Resets the data and runs the task's reset with a generator seeded by `seed`.
  void Reset(uint64_t seed) {
    mj_resetData(model_, data_);
    MoveHand({0, 0, 1.6});
    Rng rng(seed);
    task_->InitializeEpisode(model_, data_, &rng);
    mj_forward(model_, data_);
  }
  // Puts the hand (grip site) at p; the pads sit +-pad_gap/2 along world y.
  void MoveHand(const Eigen::Vector3d& p) {
    for (int i = 0; i < 3; ++i) data_->mocap_pos[3 * hand_mocap_ + i] = p[i];
  }
  void SetObject(const std::string& joint, const Eigen::Vector3d& p, double yaw = 0) {
    SetFreeJointPose(model_, data_, mj_name2id(model_, mjOBJ_JOINT, joint.c_str()), p, yaw);
  }
  void SetJoint(const std::string& joint, double q) {
    data_->qpos[model_->jnt_qposadr[mj_name2id(model_, mjOBJ_JOINT, joint.c_str())]] = q;
  }
  Eigen::Vector3d Body(const std::string& name) const {
    return BodyPos(data_, mj_name2id(model_, mjOBJ_BODY, name.c_str()));
  }
  Eigen::Vector3d Site(const std::string& name) const {
    return SitePos(data_, mj_name2id(model_, mjOBJ_SITE, name.c_str()));
  }
  double JointValue(const std::string& joint) const {
    return data_->qpos[model_->jnt_qposadr[mj_name2id(model_, mjOBJ_JOINT, joint.c_str())]];
  }
  void Forward() { mj_forward(model_, data_); }
  void Step(int n) {
    for (int i = 0; i < n; ++i) mj_step(model_, data_);
  }
  bool Success() const { return task_->Success(model_, data_); }
  double Reward() const { return task_->Reward(model_, data_); }

  Task& task() { return *task_; }
  const TaskInfo& info() const { return info_; }
  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }

  // Half the distance between the two pads' inner faces.
  static constexpr double kPadGap = 0.02;

 private:
  static std::string HandXml() {
    return "<body name=\"test_hand\" mocap=\"true\" pos=\"0 0 1.6\">\n"
           "<site name=\"grip_site\" size=\"0.005\"/>\n"
           "<geom name=\"left_pad\" type=\"box\" size=\"0.008 0.004 0.008\" pos=\"0 0.024 0\"/>\n"
           "<geom name=\"right_pad\" type=\"box\" size=\"0.008 0.004 0.008\" pos=\"0 -0.024 0\"/>\n"
           "</body>\n";
  }

  std::unique_ptr<Task> task_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  TaskInfo info_;
  int hand_mocap_ = -1;
};

}  // namespace envs::robosuite::testing

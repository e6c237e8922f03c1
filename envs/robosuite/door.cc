// RS-Door (RS: door.py, door_lock.xml): a door on a frame, latched by a hook that catches the
// latch-side post until the handle is turned; success once the hinge is open past 0.3 rad. The door is fixed
// to the world, so its root is a mocap body that InitializeEpisode places (robosuite moves the fixed body).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "envs/robosuite/robosuite_tasks.h"
#include "envs/robosuite/rs_common.h"

namespace envs::robosuite {
namespace {

using G = DoorGeometry;

constexpr double kDoorBodyToPanel = G::kPanelX - G::kHingeX;  // panel center in the hinge body, m

std::string DoorXml() {
  std::string xml = fmt::format("<body name=\"door_root\" mocap=\"true\" pos=\"{}\">\n",
                                Vec3(G::kTableX + 0.08, G::kTableY, G::kRootZ));
  const Eigen::Quaterniond frame_quat = YawQuat(-M_PI / 2);
  xml += fmt::format("<body name=\"door_frame\" pos=\"0 {:.6g} 0\" quat=\"{:.9g} 0 0 {:.9g}\">\n", G::kFrameOffsetY,
                     frame_quat.w(), frame_quat.z());
  for (const auto& [name, x] : {std::pair{"door_latch_post", G::kLatchPostX}, std::pair{"door_hinge_post", G::kHingeX}})
    xml += fmt::format("<geom name=\"{}\" type=\"cylinder\" size=\"{:.6g} {:.6g}\" pos=\"{:.6g} 0 0\" rgba=\"0.4 0.3 0.2 1\"/>\n",
                       name, G::kPostRadius, G::kPostHalfZ, x);
  xml += fmt::format("<body name=\"door\" pos=\"{:.6g} 0 0\">\n", G::kHingeX);
  xml += fmt::format(
      "<joint name=\"door_hinge\" type=\"hinge\" axis=\"0 0 1\" range=\"0 {:.6g}\" damping=\"{:.6g}\" "
      "frictionloss=\"0\"/>\n",
      G::kHingeRangeHi, G::kHingeDamping);
  xml += BoxGeom("door_panel", {kDoorBodyToPanel, 0, 0}, {G::kPanelHalfX, G::kPanelHalfY, G::kPanelHalfZ},
                 fmt::format("mass=\"{}\" friction=\"1 1 1\" rgba=\"0.75 0.6 0.4 1\"", G::kPanelMass));
  xml += fmt::format("<body name=\"door_latch\" pos=\"{}\">\n",
                     Vec3(kDoorBodyToPanel + G::kLatchX, 0, G::kLatchZ));
  xml += fmt::format(
      "<joint name=\"door_latch\" type=\"hinge\" axis=\"0 1 0\" range=\"{0:.6g} {1:.6g}\" stiffness=\"{2:.6g}\" "
      "springref=\"0\" frictionloss=\"{3:.6g}\" damping=\"0.01\"/>\n",
      -G::kLatchRange, G::kLatchRange, G::kLatchStiffness, G::kLatchFrictionLoss);
  xml += fmt::format("<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"0.002 0.002 0.002\"/>\n", G::kLatchMass);
  xml += BoxGeom("door_handle", {G::kHandleX, G::kHandleY, 0}, {G::kHandleHalfX, G::kHandleHalfY, G::kHandleHalfZ},
                 "friction=\"1 0.005 0.0001\" rgba=\"0.8 0.8 0.85 1\"");
  xml += BoxGeom("door_hook", {G::kHookX, G::kHookY, 0}, {G::kHookHalfX, G::kHookHalfY, G::kHookHalfZ},
                 "rgba=\"0.8 0.8 0.85 1\"");
  // Visual stem through the panel (the latch's own collision geoms never touch the panel: parent filter).
  xml += fmt::format(
      "<geom type=\"cylinder\" fromto=\"0 {:.6g} 0 0 {:.6g} 0\" size=\"0.012\" contype=\"0\" conaffinity=\"0\" "
      "rgba=\"0.8 0.8 0.85 1\"/>\n",
      G::kHandleY, G::kHookY);
  xml += fmt::format("<site name=\"door_handle_site\" pos=\"{}\" size=\"0.01\" rgba=\"0 1 0 0\"/>\n",
                     Vec3(G::kHandleSiteX, G::kHandleY, 0));
  return xml + "</body>\n</body>\n</body>\n</body>\n";
}

class DoorTask final : public Task {
 public:
  TaskInfo Info() const override {
    TaskInfo info;
    info.name = "RS-Door";
    info.suite = "robosuite";
    info.description = "open the door.";
    info.horizon = 25;
    info.action_dim = 7;
    info.plan = {{"door handle", "grasp"}};
    info.objects = {NamedObject("door", {"door"}, false),
                    NamedObject("door_handle", {"door handle", "handle"}, false)};
    RegionInfo handle = NamedRegion("door_handle", {"door handle", "handle"});
    handle.half_extent = {G::kHandleHalfX, G::kHandleHalfY, G::kHandleHalfZ};
    handle.object_index = 1;
    info.regions = {handle};
    return info;
  }

  std::string SceneXml() const override {
    return FloorXml() + TableXml("table", G::kTableX, G::kTableY, G::kTableTopZ, G::kTableSizeX, G::kTableSizeY,
                                 G::kTableThickness, false) +
           DoorXml();
  }

  void Bind(const mjModel* model, TaskInfo* info) override {
    robot_ = FindRobotHandles(model);
    root_mocap_ = model->body_mocapid[RequireId(model, mjOBJ_BODY, "door_root", "RS-Door")];
    hinge_ = RequireId(model, mjOBJ_JOINT, "door_hinge", "RS-Door");
    latch_ = RequireId(model, mjOBJ_JOINT, "door_latch", "RS-Door");
    handle_site_ = RequireId(model, mjOBJ_SITE, "door_handle_site", "RS-Door");
    const int door = RequireId(model, mjOBJ_BODY, "door", "RS-Door");
    const int latch_body = RequireId(model, mjOBJ_BODY, "door_latch", "RS-Door");
    info->objects[0].body_id = door;
    info->objects[0].geom_ids = GeomsOfSubtree(model, RequireId(model, mjOBJ_BODY, "door_frame", "RS-Door"));
    info->objects[1].body_id = latch_body;
    // The handle bar only: the latch's hook sits behind the panel and its stem is visual, so neither is what a
    // camera sees or a hand grasps (a subtree box moved the vision estimate's model offset by ~6 cm); they keep
    // the door's segmentation id.
    info->objects[1].geom_ids = {RequireId(model, mjOBJ_GEOM, "door_handle", "RS-Door")};
    // Nominal handle position (door at the middle of its reset ranges); the live one is in State.
    info->regions[0].center_w = NominalHandlePos();
  }

  void InitializeEpisode(const mjModel* model, mjData* data, Rng* rng) override {
    const double x = G::kTableX + Uniform(rng, G::kRootDxLo, G::kRootDxHi);
    const double y = G::kTableY + Uniform(rng, -G::kRootDyRange, G::kRootDyRange);
    const double yaw = Uniform(rng, G::kYawLo, G::kYawHi);
    const Eigen::Quaterniond q = YawQuat(yaw);
    const double pos[3] = {x, y, G::kRootZ};
    const double quat[4] = {q.w(), q.x(), q.y(), q.z()};
    std::copy(pos, pos + 3, data->mocap_pos + 3 * root_mocap_);
    std::copy(quat, quat + 4, data->mocap_quat + 4 * root_mocap_);
    for (int joint : {hinge_, latch_}) {
      data->qpos[model->jnt_qposadr[joint]] = 0;
      data->qvel[model->jnt_dofadr[joint]] = 0;
    }
  }

  // robosuite: 1 on success, else 0.25 reach(handle) + min(0.25 |latch| / (pi/2), 0.25); reward_scale 1.
  double Reward(const mjModel* model, const mjData* data) const override {
    if (Success(model, data)) return 1.0;
    const double reach = G::kReachWeight * Closeness((SitePos(data, handle_site_) - GripPos(data, robot_)).norm());
    const double turn = std::min(G::kLatchWeight * std::abs(LatchAngle(model, data)) / (M_PI / 2), G::kLatchWeight);
    return reach + turn;
  }

  bool Success(const mjModel* model, const mjData* data) const override {
    return HingeAngle(model, data) > G::kSuccessAngle;
  }

  std::map<std::string, double> JointReadings(const mjModel* model, const mjData* data) const override {
    return {{"door_hinge", HingeAngle(model, data)}, {"door_latch", LatchAngle(model, data)}};
  }

 private:
  double HingeAngle(const mjModel* model, const mjData* data) const { return data->qpos[model->jnt_qposadr[hinge_]]; }
  double LatchAngle(const mjModel* model, const mjData* data) const { return data->qpos[model->jnt_qposadr[latch_]]; }

  static Eigen::Vector3d NominalHandlePos() {
    const double yaw = (G::kYawLo + G::kYawHi) / 2;
    const Eigen::Vector3d root(G::kTableX + (G::kRootDxLo + G::kRootDxHi) / 2, G::kTableY, G::kRootZ);
    const Eigen::Matrix3d r_root = YawQuat(yaw).toRotationMatrix();
    const Eigen::Matrix3d r_frame = r_root * YawQuat(-M_PI / 2).toRotationMatrix();
    const Eigen::Vector3d in_frame(G::kHingeX + kDoorBodyToPanel + G::kLatchX + G::kHandleSiteX, G::kHandleY,
                                   G::kLatchZ);
    return root + r_root * Eigen::Vector3d(0, G::kFrameOffsetY, 0) + r_frame * in_frame;
  }

  RobotHandles robot_;
  int root_mocap_ = -1;
  int hinge_ = -1;
  int latch_ = -1;
  int handle_site_ = -1;
};

}  // namespace

std::unique_ptr<Task> MakeDoorTask() { return std::make_unique<DoorTask>(); }

}  // namespace envs::robosuite

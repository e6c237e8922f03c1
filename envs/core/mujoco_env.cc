#include "envs/core/mujoco_env.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "envs/core/arm_dynamics.h"
#include "envs/core/controllers.h"
#include "envs/core/model_builder.h"
#include "envs/core/mujoco_util.h"
#include "envs/core/renderer.h"
#include "envs/core/robot.h"

namespace envs {
namespace {

void RequireFinite(const Eigen::VectorXd& v, int expected_size, const char* what, const std::string& task) {
  if (v.size() != expected_size) {
    throw std::invalid_argument(
        fmt::format("{}: {} has {} entries, expected {}", task, what, v.size(), expected_size));
  }
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw std::invalid_argument(fmt::format("{}: {} entry {} is not finite ({})", task, what, i, v[i]));
    }
  }
}

bool IsDescendant(const mjModel* m, int body, int ancestor) {
  for (; body > 0; body = m->body_parentid[body]) {
    if (body == ancestor) return true;
  }
  return ancestor == 0;
}

// Segmentation id per geom: robot subtree -> kSegRobot, an object's body subtree or listed geoms -> its index.
std::vector<int32_t> SegmentationOfGeoms(const mjModel* m, const TaskInfo& info, int robot_root) {
  std::vector<int32_t> seg(m->ngeom, -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    if (IsDescendant(m, body, robot_root)) {
      seg[g] = kSegRobot;
      continue;
    }
    for (size_t o = 0; o < info.objects.size(); ++o) {
      const int root = info.objects[o].body_id;
      if (root > 0 && IsDescendant(m, body, root)) seg[g] = static_cast<int32_t>(o);
    }
  }
  for (size_t o = 0; o < info.objects.size(); ++o) {
    for (int g : info.objects[o].geom_ids) {
      if (g >= 0 && g < m->ngeom) seg[g] = static_cast<int32_t>(o);
    }
  }
  return seg;
}

bool Contains(const std::vector<int>& ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

// The task's robot, checked against the registry so that the message names the task.
std::unique_ptr<Robot> TaskRobot(const RobotPlacement& placement, const std::string& task) {
  const std::vector<std::string> names = RobotNames();
  if (std::find(names.begin(), names.end(), placement.robot) == names.end())
    throw std::invalid_argument(fmt::format("task '{}': unknown robot '{}' (known: {})", task, placement.robot,
                                            fmt::join(names, ", ")));
  return MakeRobot(placement.robot);
}

// Step()'s controller: the placement's, or the robot's first.
ControllerKind TaskController(const RobotPlacement& placement, const RobotSpec& robot, const std::string& task) {
  std::vector<std::string> offered;
  for (ControllerKind k : robot.controllers) {
    if (k != ControllerKind::kJointTarget) offered.push_back(AsString(k));
  }
  if (offered.empty()) throw std::invalid_argument(fmt::format("robot '{}' offers no Step() controller", robot.name));
  const std::string name = placement.controller.empty() ? offered.front() : placement.controller;
  if (std::find(offered.begin(), offered.end(), name) == offered.end())
    throw std::invalid_argument(fmt::format("task '{}': robot '{}' has no controller '{}' (offered: {})", task,
                                            robot.name, name, fmt::join(offered, ", ")));
  return ControllerFromString(name);
}

// Bodies of the fingers and everything below them.
std::vector<bool> FingerBodies(const mjModel* m, const std::vector<int>& finger_joints) {
  std::vector<bool> finger(m->nbody, false);
  for (int b = 1; b < m->nbody; ++b) {
    for (int j : finger_joints) finger[b] = finger[b] || IsDescendant(m, b, m->jnt_bodyid[j]);
  }
  return finger;
}

// The Env API's view of the robot, resolved in `m`.
RobotInfo MakeRobotInfo(const mjModel* m, const RobotSpec& spec, const ArmIndex& arm, ControllerKind controller,
                        const RobotPlacement& placement) {
  RobotInfo r;
  r.name = spec.name;
  r.controller = AsString(controller);
  for (ControllerKind k : spec.controllers) r.controllers.push_back(AsString(k));
  r.arm_qpos_adr = arm.qpos_adr;
  r.arm_dof_adr = arm.dof_adr;
  r.arm_lower = arm.lower;
  r.arm_upper = arm.upper;
  r.ee_site_id = arm.site_id;
  r.root_body_id = RequireId(m, mjOBJ_BODY, spec.root_body);
  r.hand_body_id = arm.hand_body;
  const int left = RequireId(m, mjOBJ_JOINT, spec.gripper.left_joint);
  const int right = RequireId(m, mjOBJ_JOINT, spec.gripper.right_joint);
  const std::vector<bool> finger = FingerBodies(m, {left, right});
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (IsDescendant(m, b, r.hand_body_id) && !finger[b]) r.palm_geoms.push_back(g);
  }
  r.left_pad_geoms = {RequireId(m, mjOBJ_GEOM, spec.gripper.left_pad)};
  r.right_pad_geoms = {RequireId(m, mjOBJ_GEOM, spec.gripper.right_pad)};
  r.left_finger_qpos_adr = m->jnt_qposadr[left];
  r.right_finger_qpos_adr = m->jnt_qposadr[right];
  r.left_finger_open = spec.gripper.left_open;
  r.right_finger_open = spec.gripper.right_open;
  if (!spec.mocap_body.empty()) r.mocap_body_id = RequireId(m, mjOBJ_BODY, spec.mocap_body);
  r.base_pos_w = placement.base_pos_w;
  r.wrist_camera = spec.wrist_camera;
  return r;
}

// The robot's description with the task's mocap box (if it sets one) as the mocap workspace.
RobotSpec WithMocapBox(const RobotSpec& spec, const RobotPlacement& placement) {
  RobotSpec out = spec;
  if (placement.mocap_box_w) {
    out.mocap.workspace_lo = placement.mocap_box_w->min() - placement.base_pos_w;
    out.mocap.workspace_hi = placement.mocap_box_w->max() - placement.base_pos_w;
  }
  return out;
}

class MujocoEnv final : public Env {
 public:
  explicit MujocoEnv(std::unique_ptr<Task> task) : task_(std::move(task)) {
    info_ = task_->Info();
    const RobotPlacement placement = task_->Placement();
    robot_ = TaskRobot(placement, info_.name);
    const RobotSpec& spec = robot_->spec();
    const ControllerKind controller = TaskController(placement, spec, info_.name);
    model_ = CompileMjcf(AssembleMjcf(*task_, *robot_, info_.name), fmt::format("task '{}'", info_.name));
    task_->Bind(model_.get(), &info_);
    if (info_.cameras.empty()) info_.cameras = DefaultCameraNames(spec);
    data_ = DataPtr(mj_makeData(model_.get()));
    arm_ = ResolveArm(model_.get(), spec);
    if (static_cast<int>(spec.init_qpos.size()) != arm_.dof())
      throw std::invalid_argument(fmt::format("robot '{}': {} reset joint values for {} arm joints", spec.name,
                                              spec.init_qpos.size(), arm_.dof()));
    controller_ = MakeArmController(controller, WithMocapBox(spec, placement), arm_, placement.base_pos_w);
    info_.action_dim = controller_->action_dim() + 1;  // + gripper
    if (std::find(spec.controllers.begin(), spec.controllers.end(), ControllerKind::kJointTarget) != spec.controllers.end())
      joint_target_ = MakeJointTargetController(arm_, spec.joint_target);
    gripper_.emplace(model_.get(), RequireId(model_.get(), mjOBJ_ACTUATOR, spec.gripper.left_actuator),
                     RequireId(model_.get(), mjOBJ_ACTUATOR, spec.gripper.right_actuator), spec.gripper.speed,
                     spec.gripper.direct);
    robot_info_ = MakeRobotInfo(model_.get(), spec, arm_, controller, placement);
    seg_of_geom_ = SegmentationOfGeoms(model_.get(), info_, robot_info_.root_body_id);
    physics_ = task_->Physics();
    if (physics_.substeps_per_step < 1 || std::abs(model_->opt.timestep - physics_.timestep_s) > 1e-12) {
      throw std::invalid_argument(fmt::format("task '{}': timestep {} s x {} substeps (the task asks for {} s)",
                                              info_.name, model_->opt.timestep, physics_.substeps_per_step,
                                              physics_.timestep_s));
    }
    info_.physics_substeps = physics_.substeps_per_step;
    info_.physics_timestep_s = physics_.timestep_s;
  }

  const TaskInfo& task() const override { return info_; }

  Obs Reset(uint64_t seed) override {
    Rng rng(seed);
    mjModel* m = model_.get();
    mjData* d = data_.get();
    mj_resetData(m, d);
    const RobotSpec& spec = robot_->spec();
    if (spec.init_noise_sigma > 0) {
      std::normal_distribution<double> noise(0.0, spec.init_noise_sigma);
      for (int i = 0; i < arm_.dof(); ++i) d->qpos[arm_.qpos_adr[i]] = spec.init_qpos[i] + noise(rng);
    } else {
      for (int i = 0; i < arm_.dof(); ++i) d->qpos[arm_.qpos_adr[i]] = spec.init_qpos[i];
    }
    d->qpos[robot_info_.left_finger_qpos_adr] = spec.gripper.left_open;
    d->qpos[robot_info_.right_finger_qpos_adr] = spec.gripper.right_open;
    if (arm_.mocap_id >= 0) {
      mj_kinematics(m, d);
      MocapToHand();
    }
    gripper_->Reset();
    task_->InitializeEpisode(m, d, &rng);
    mj_forward(m, d);
    controller_->Reset(d);
    steps_ = 0;
    fault_.clear();
    return MakeObs();
  }

  StepResult Step(const Eigen::VectorXd& action) override {
    RequireFinite(action, info_.action_dim, "action", info_.name);
    if (!fault_.empty()) return FaultResult();
    const Eigen::VectorXd a = action.cwiseMax(-1.0).cwiseMin(1.0);
    const int arm_dims = controller_->action_dim();
    controller_->SetAction(model_.get(), data_.get(), a.head(arm_dims));
    const double grip = a[arm_dims];
    RunSubsteps([&](const mjModel* m, mjData* d) {
      gripper_->ApplySubstep(d, grip);
      controller_->ApplySubstep(m, d);
    });
    return FinishStep();
  }

  StepResult StepJointTarget(const Eigen::VectorXd& q_target, double gripper_action) override {
    if (!joint_target_)
      throw std::logic_error(fmt::format("{}: robot '{}' has no joint-target controller (it offers: {})", info_.name,
                                         robot_info_.name, fmt::join(robot_info_.controllers, ", ")));
    RequireFinite(q_target, arm_.dof(), "joint target", info_.name);
    if (!std::isfinite(gripper_action)) {
      throw std::invalid_argument(fmt::format("{}: gripper action is not finite ({})", info_.name, gripper_action));
    }
    if (!fault_.empty()) return FaultResult();
    joint_target_->SetTarget(q_target);
    const double grip = std::clamp(gripper_action, -1.0, 1.0);
    RunSubsteps([&](const mjModel* m, mjData* d) {
      gripper_->ApplySubstep(d, grip);
      joint_target_->ApplySubstep(m, d);
    });
    return FinishStep();
  }

  Frame Render(const CameraRequest& request) override {
    if (!renderer_) renderer_ = std::make_unique<Renderer>(model_.get(), seg_of_geom_);
    return renderer_->Render(data_.get(), request);
  }

  void SetObservationCameras(std::vector<CameraRequest> requests) override {
    for (const auto& r : requests) {
      if (mj_name2id(model_.get(), mjOBJ_CAMERA, r.camera.c_str()) < 0) {
        throw std::invalid_argument(fmt::format("{}: unknown camera '{}'", info_.name, r.camera));
      }
    }
    obs_cameras_ = std::move(requests);
  }

  State GetState() const override {
    State s;
    for (const auto& o : info_.objects) {
      ObjectState os;
      if (o.body_id >= 0) {
        os.pos_w = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * o.body_id);
        const double* q = data_->xquat + 4 * o.body_id;
        os.quat_w = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      }
      s.objects.push_back(os);
    }
    s.joints = task_->JointReadings(model_.get(), data_.get());
    return s;
  }

  bool Success() const override { return task_->Success(model_.get(), data_.get()); }
  double Reward() const override { return task_->Reward(model_.get(), data_.get()); }
  int steps() const override { return steps_; }
  const mjModel* model() const override { return model_.get(); }
  const mjData* data() const override { return data_.get(); }
  const RobotInfo& robot() const override { return robot_info_; }
  int sim_warnings() const override { return WarningTotal(); }

  void TeleportArm(const Eigen::VectorXd& q, int held_object) override;
  bool IsGrasped(int object_index) const override;

 private:
  // Puts the mocap body at the hand's pose (the weld's relative pose is the identity). Needs kinematics on data_.
  void MocapToHand() {
    mjData* d = data_.get();
    const int hand = arm_.hand_body;
    std::copy(d->xpos + 3 * hand, d->xpos + 3 * hand + 3, d->mocap_pos + 3 * arm_.mocap_id);
    std::copy(d->xquat + 4 * hand, d->xquat + 4 * hand + 4, d->mocap_quat + 4 * arm_.mocap_id);
  }

  // Runs the task's substeps (robosuite: 25) with `control` writing d->ctrl between mj_step2 / mj_step1 pairs; stops on a fault.
  template <typename Control>
  void RunSubsteps(Control control) {
    const mjModel* m = model_.get();
    mjData* d = data_.get();
    for (int k = 0; k < physics_.substeps_per_step; ++k) {
      control(m, d);
      mj_step2(m, d);
      mj_step1(m, d);  // position/velocity stages of the new state: next substep's controller and Obs use them
      if (CheckFault()) break;
    }
  }

  // Flags bad qpos/qvel/qacc warnings (MuJoCo then resets the state silently) or non-finite state.
  bool CheckFault() {
    const mjData* d = data_.get();
    for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
      if (d->warning[w].number > 0) {
        fault_ = fmt::format("simulation unstable: MuJoCo warning {} (dof {}) at step {}", w, d->warning[w].lastinfo,
                             steps_);
        return true;
      }
    }
    for (int i = 0; i < model_->nv; ++i) {
      if (!std::isfinite(d->qvel[i]) || !std::isfinite(d->qacc[i])) {
        fault_ = fmt::format("simulation unstable: non-finite velocity/acceleration at dof {} at step {}", i, steps_);
        return true;
      }
    }
    return false;
  }

  int WarningTotal() const {
    int total = 0;
    for (int w = 0; w < mjNWARNING; ++w) total += data_->warning[w].number;
    return total;
  }

  StepResult FinishStep() {
    if (fault_.empty()) task_->AfterStep(model_.get(), data_.get());
    ++steps_;
    if (!fault_.empty()) return FaultResult();
    StepResult r;
    r.obs = MakeObs();
    r.reward = Reward();
    r.success = Success();
    r.truncated = info_.horizon > 0 && steps_ >= info_.horizon;
    return r;
  }

  StepResult FaultResult() {
    StepResult r;
    r.obs = MakeObs();
    r.terminated = true;
    r.truncated = info_.horizon > 0 && steps_ >= info_.horizon;
    r.error = fault_;
    return r;
  }

  Obs MakeObs() {
    const mjData* d = data_.get();
    Obs obs;
    obs.ee_pos_w = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * arm_.site_id);
    const Eigen::Matrix3d r = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * arm_.site_id);
    obs.ee_quat_w = Eigen::Quaterniond(r).normalized();
    obs.gripper_opening = d->qpos[robot_info_.left_finger_qpos_adr] - d->qpos[robot_info_.right_finger_qpos_adr];
    obs.joint_pos = ArmQpos(d, arm_);
    obs.joint_vel.resize(arm_.dof());
    ArmQvel(d, arm_, obs.joint_vel);
    for (const auto& req : obs_cameras_) obs.frames[req.camera] = Render(req);
    return obs;
  }

  std::unique_ptr<Task> task_;
  std::unique_ptr<Robot> robot_;
  TaskInfo info_;
  ModelPtr model_;
  DataPtr data_;
  ArmIndex arm_;
  RobotInfo robot_info_;
  std::unique_ptr<ArmController> controller_;             // Step()'s
  std::unique_ptr<JointTargetController> joint_target_;   // StepJointTarget's, null when not offered
  std::optional<GripperController> gripper_;
  std::unique_ptr<Renderer> renderer_;
  std::vector<CameraRequest> obs_cameras_;
  std::vector<int32_t> seg_of_geom_;
  PhysicsOptions physics_;
  int steps_ = 0;
  std::string fault_;  // non-empty once the episode hit a simulation fault
};

void MujocoEnv::TeleportArm(const Eigen::VectorXd& q, int held_object) {
  RequireFinite(q, arm_.dof(), "teleport joint vector", info_.name);
  mjModel* m = model_.get();
  mjData* d = data_.get();
  // The held object's pose in the grip-site frame, kept fixed across the teleport.
  std::optional<Eigen::Isometry3d> site_from_object;
  int free_qpos = -1, free_dof = -1;
  if (held_object >= 0) {
    if (held_object >= static_cast<int>(info_.objects.size())) {
      throw std::invalid_argument(fmt::format("{}: held object index {} out of range", info_.name, held_object));
    }
    const int body = info_.objects[held_object].body_id;
    const int jnt = body >= 0 ? m->body_jntadr[body] : -1;
    if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE) {
      throw std::invalid_argument(fmt::format("{}: held object '{}' has no free joint", info_.name,
                                              info_.objects[held_object].name));
    }
    free_qpos = m->jnt_qposadr[jnt];
    free_dof = m->jnt_dofadr[jnt];
    auto pose_of = [](const double* pos, const double* mat) {
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat);
      t.translation() = Eigen::Map<const Eigen::Vector3d>(pos);
      return t;
    };
    site_from_object = pose_of(d->site_xpos + 3 * arm_.site_id, d->site_xmat + 9 * arm_.site_id).inverse() *
                       pose_of(d->xpos + 3 * body, d->xmat + 9 * body);
  }
  for (int i = 0; i < arm_.dof(); ++i) {
    d->qpos[arm_.qpos_adr[i]] = q[i];
    d->qvel[arm_.dof_adr[i]] = 0.0;
  }
  if (site_from_object || arm_.mocap_id >= 0) mj_kinematics(m, d);
  if (arm_.mocap_id >= 0) MocapToHand();
  if (site_from_object) {
    Eigen::Isometry3d site = Eigen::Isometry3d::Identity();
    site.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * arm_.site_id);
    site.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * arm_.site_id);
    const Eigen::Isometry3d object = site * *site_from_object;
    const Eigen::Quaterniond quat(object.linear());
    for (int k = 0; k < 3; ++k) d->qpos[free_qpos + k] = object.translation()[k];
    d->qpos[free_qpos + 3] = quat.w();
    d->qpos[free_qpos + 4] = quat.x();
    d->qpos[free_qpos + 5] = quat.y();
    d->qpos[free_qpos + 6] = quat.z();
    for (int k = 0; k < 6; ++k) d->qvel[free_dof + k] = 0.0;
  }
  mj_forward(m, d);
}

bool MujocoEnv::IsGrasped(int object_index) const {
  if (object_index < 0 || object_index >= static_cast<int>(info_.objects.size())) {
    throw std::invalid_argument(fmt::format("{}: object index {} out of range", info_.name, object_index));
  }
  bool left = false, right = false;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    for (auto [pad, other] : {std::pair{c.geom1, c.geom2}, std::pair{c.geom2, c.geom1}}) {
      if (seg_of_geom_[other] != object_index) continue;
      left = left || Contains(robot_info_.left_pad_geoms, pad);
      right = right || Contains(robot_info_.right_pad_geoms, pad);
    }
  }
  return left && right;
}

}  // namespace

std::unique_ptr<Env> MakeMujocoEnv(std::unique_ptr<Task> task) {
  if (!task) throw std::invalid_argument("MakeMujocoEnv: null task");
  return std::make_unique<MujocoEnv>(std::move(task));
}

}  // namespace envs

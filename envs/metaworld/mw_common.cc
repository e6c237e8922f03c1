#include "envs/metaworld/mw_common.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "envs/core/mujoco_util.h"
#include "envs/core/sawyer.h"

namespace envs::metaworld {
namespace {

// Scene (README "Scene"): table top at z = 0 spanning x +-0.7, y 0.2..1.0; walls 12 cm high; floor at -0.913.
constexpr double kTableHalf[3] = {0.7, 0.4, 0.46};
constexpr double kTableCenterY = 0.6;
constexpr double kWallHalfHeight = 0.06;
constexpr double kFloorZ = -0.913;
// Physics (README "Physics"): 2.5 ms steps, 5 per env step, Newton with elliptic cones, 50 iterations.
constexpr double kTimestep = 0.0025;
constexpr int kFrameSkip = 5;
constexpr int kSolverIterations = 50;
constexpr double kSolverTolerance = 1e-10;
// long_tail's scale for value 0.1 at the margin: sqrt(1 / 0.1 - 1).
const double kLongTailScale = std::sqrt(1.0 / 0.1 - 1.0);

double UnitDraw(std::mt19937_64* engine) { return static_cast<double>((*engine)() >> 11) * 0x1.0p-53; }

}  // namespace

double Tolerance(double x, double lo, double hi, double margin) {
  if (x >= lo && x <= hi) return 1.0;
  if (margin <= 0) return 0.0;
  const double d = (x < lo ? lo - x : x - hi) / margin;
  return 1.0 / ((d * kLongTailScale) * (d * kLongTailScale) + 1.0);
}

double Hamacher(double a, double b) {
  const double denominator = a + b - a * b;
  return denominator > 0 ? a * b / denominator : 0.0;
}

SawyerHandles FindSawyer(const mjModel* m, const std::string& task) {
  auto id = [&](int type, const char* name) {
    const int i = mj_name2id(m, type, name);
    if (i < 0) throw std::invalid_argument(fmt::format("task '{}': the Sawyer has no '{}'", task, name));
    return i;
  };
  SawyerHandles s;
  s.hand_body = id(mjOBJ_BODY, sawyer::kHandBody);
  s.left_pad_body = id(mjOBJ_BODY, sawyer::kLeftPadBody);
  s.right_pad_body = id(mjOBJ_BODY, sawyer::kRightPadBody);
  s.left_tip_site = id(mjOBJ_SITE, sawyer::kLeftTipSite);
  s.right_tip_site = id(mjOBJ_SITE, sawyer::kRightTipSite);
  s.left_finger_actuator = id(mjOBJ_ACTUATOR, sawyer::kLeftFingerActuator);
  s.right_finger_actuator = id(mjOBJ_ACTUATOR, sawyer::kRightFingerActuator);
  for (int j = 0; j < sawyer::kArmDof; ++j) {
    const std::string name = fmt::format("sawyer_j{}", j);
    s.arm_dof_adr.push_back(m->jnt_dofadr[id(mjOBJ_JOINT, name.c_str())]);
  }
  return s;
}

Eigen::Vector3d SitePos(const mjData* d, int site) { return Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site); }
Eigen::Vector3d BodyPos(const mjData* d, int body) { return Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body); }
Eigen::Vector4d BodyQuat(const mjData* d, int body) { return Eigen::Map<const Eigen::Vector4d>(d->xquat + 4 * body); }

Eigen::Vector3d HandPos(const mjData* d, const SawyerHandles& s) { return BodyPos(d, s.hand_body); }

Eigen::Vector3d TcpCenter(const mjData* d, const SawyerHandles& s) {
  return 0.5 * (SitePos(d, s.left_tip_site) + SitePos(d, s.right_tip_site));
}

double GripperCommand(const mjData* d, const SawyerHandles& s) { return d->ctrl[s.right_finger_actuator]; }

double FingerGapNormalized(const mjData* d, const SawyerHandles& s) {
  return std::clamp((SitePos(d, s.right_tip_site) - SitePos(d, s.left_tip_site)).norm() / 0.1, 0.0, 1.0);
}

double GripperCaging(const mjData* d, const SawyerHandles& s, const Eigen::Vector3d& obj, const EpisodeStart& start,
                     const CagingParams& p) {
  // y: each pad between obj_radius and pad_success_thresh of the object, with a margin that grows as the object
  // leaves its start (README "Rewards").
  double caging_lr[2];
  const int pads[2] = {s.left_pad_body, s.right_pad_body};
  for (int i = 0; i < 2; ++i) {
    const double pad_y = BodyPos(d, pads[i]).y();
    const double margin = std::abs(std::abs(pad_y - start.obj_init.y()) - p.pad_success_thresh);
    caging_lr[i] = Tolerance(std::abs(pad_y - obj.y()), p.obj_radius, p.pad_success_thresh, margin);
  }
  const double caging_y = Hamacher(caging_lr[0], caging_lr[1]);
  // xz: the TCP over the object.
  const Eigen::Vector3d tcp = TcpCenter(d, s);
  const Eigen::Vector2d obj_init_xz(start.obj_init.x(), start.obj_init.z());
  const Eigen::Vector2d tcp_init_xz(start.tcp_init.x(), start.tcp_init.z());
  const double xz_margin = (obj_init_xz - tcp_init_xz).norm() - p.xz_thresh;
  const double caging_xz = Tolerance((Eigen::Vector2d(tcp.x(), tcp.z()) - Eigen::Vector2d(obj.x(), obj.z())).norm(),
                                     0.0, p.xz_thresh, xz_margin);
  const double closed = std::min(std::max(0.0, GripperCommand(d, s)), p.desired_effort) / p.desired_effort;
  const double caging = Hamacher(caging_y, caging_xz);
  const double gripping = caging > 0.97 ? closed : 0.0;
  const double caging_and_gripping = Hamacher(caging, gripping);
  if (p.density == CagingDensity::kHigh) return (caging_and_gripping + caging) / 2;
  const double reach_margin = std::abs((start.obj_init - start.tcp_init).norm() - p.object_reach_radius);
  const double reach = Tolerance((obj - tcp).norm(), 0.0, p.object_reach_radius, reach_margin);
  return (caging_and_gripping + reach) / 2;
}

Eigen::Vector3d SnapXToHand(Eigen::Vector3d obj, const Eigen::Vector3d& hand, double half_length) {
  if (std::abs(obj.x() - hand.x()) < half_length) obj.x() = hand.x();
  return obj;
}

double QuatReward(const Eigen::Vector4d& quat, const Eigen::Vector4d& ideal) {
  return std::max(1.0 - (quat - ideal).norm() / 0.4, 0.0);
}

uint64_t GoalSeed(const std::string& task) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : task) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::vector<Eigen::VectorXd> FixedGoals(const std::string& task, const GoalSpace& space) {
  std::mt19937_64 engine(GoalSeed(task));
  std::vector<Eigen::VectorXd> goals;
  while (static_cast<int>(goals.size()) < kNumGoals) {
    Eigen::VectorXd g(space.lo.size());
    for (int i = 0; i < g.size(); ++i) g[i] = space.lo[i] + UnitDraw(&engine) * (space.hi[i] - space.lo[i]);
    if (!space.accept || space.accept(g)) goals.push_back(g);
  }
  return goals;
}

MetaWorldTask::MetaWorldTask(MetaWorldSpec spec) : spec_(std::move(spec)) {
  if (spec_.goal != kRandomGoal && (spec_.goal < 0 || spec_.goal >= kNumGoals)) {
    throw std::invalid_argument(fmt::format("task '{}': goal index {} is outside 0-{} (Meta-World has {} fixed goals "
                                            "per task)", spec_.name, spec_.goal, kNumGoals - 1, kNumGoals));
  }
  goals_ = FixedGoals(spec_.name, spec_.goals);
}

TaskInfo MetaWorldTask::Info() const {
  TaskInfo info;
  info.name = spec_.name;
  info.suite = "metaworld";
  info.description = spec_.description;
  info.horizon = kHorizon;
  info.action_dim = 4;
  info.action_repeat = kActionRepeat;
  info.plan = spec_.plan;
  info.cameras = {"agentview", "frontview", "sideview", "birdview", "corner", "corner2",
                  "corner3",   "topview",   "eye_in_hand", "gripperPOVpos", "gripperPOVneg"};
  AddObjects(&info);
  return info;
}

std::string MetaWorldTask::SceneXml() const {
  const Eigen::Vector3d target(0, 0.62, 0.05);
  std::string xml;
  xml += "<light name=\"mw_light0\" directional=\"true\" castshadow=\"false\" pos=\"-1 -1 1\" dir=\"1 1 -1\" "
         "diffuse=\"0.3 0.3 0.3\" specular=\"0.1 0.1 0.1\"/>\n";
  xml += "<light name=\"mw_light1\" directional=\"true\" castshadow=\"false\" pos=\"1 -1 1\" dir=\"-1 1 -1\" "
         "diffuse=\"0.3 0.3 0.3\" specular=\"0.1 0.1 0.1\"/>\n";
  xml += "<light name=\"mw_light2\" directional=\"true\" castshadow=\"false\" pos=\"0 1 1\" dir=\"0 -1 -1\" "
         "diffuse=\"0.3 0.3 0.3\" specular=\"0.1 0.1 0.1\"/>\n";
  xml += fmt::format("<geom name=\"floor\" type=\"plane\" pos=\"0 0 {}\" size=\"4 4 0.1\" contype=\"0\" "
                     "conaffinity=\"3\" rgba=\"0.35 0.35 0.38 1\"/>\n", kFloorZ);
  xml += FixedBox("table", {0, kTableCenterY, -kTableHalf[2]}, {kTableHalf[0], kTableHalf[1], kTableHalf[2]},
                  "rgba=\"0.62 0.48 0.34 1\"");
  const double wz = kWallHalfHeight;
  xml += FixedBox("wall_near", {0, kTableCenterY - 0.39, wz}, {0.7, 0.01, wz}, "rgba=\"0.6 0.6 0.62 1\"");
  xml += FixedBox("wall_far", {0, kTableCenterY + 0.39, wz}, {0.7, 0.01, wz}, "rgba=\"0.6 0.6 0.62 1\"");
  xml += FixedBox("wall_left", {-0.69, kTableCenterY, wz}, {0.01, 0.38, wz}, "rgba=\"0.6 0.6 0.62 1\"");
  xml += FixedBox("wall_right", {0.69, kTableCenterY, wz}, {0.01, 0.38, wz}, "rgba=\"0.6 0.6 0.62 1\"");
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), y = Eigen::Vector3d::UnitY();
  xml += LookAtCamera("agentview", {0, 1.45, 0.75}, target, z, 50);
  xml += LookAtCamera("frontview", {0, 1.8, 1.0}, target, z, 45);
  xml += LookAtCamera("sideview", {1.25, 0.62, 0.45}, target, z, 45);
  xml += LookAtCamera("birdview", {0, 0.6, 1.6}, {0, 0.6, 0}, y, 45);
  xml += LookAtCamera("corner", {-1.0, 1.3, 0.7}, target, z, 45);
  xml += LookAtCamera("corner2", {1.1, 1.3, 0.8}, target, z, 45);
  xml += LookAtCamera("corner3", {0.9, 0.0, 0.9}, target, z, 45);
  xml += LookAtCamera("topview", {0, 0.5, 1.5}, {0, 0.5, 0}, y, 45);
  return xml + ObjectsXml();
}

RobotPlacement MetaWorldTask::Placement() const {
  RobotPlacement p;
  p.robot = sawyer::kRobotName;
  p.base_pos_w = Eigen::Vector3d::Zero();
  p.controller = "mocap_xyz";
  p.mocap_box_w = Eigen::AlignedBox3d(spec_.hand_low, spec_.hand_high);
  return p;
}

PhysicsOptions MetaWorldTask::Physics() const {
  PhysicsOptions p;
  p.timestep_s = kTimestep;
  p.substeps_per_step = kFrameSkip;
  p.elliptic_cones = true;
  p.solver_iterations = kSolverIterations;
  p.solver_tolerance = kSolverTolerance;
  return p;
}

void MetaWorldTask::Bind(const mjModel* model, TaskInfo* info) {
  sawyer_ = FindSawyer(model, spec_.name);
  BindObjects(model, info);
}

void MetaWorldTask::InitializeEpisode(const mjModel* model, mjData* data, Rng* rng) {
  goal_index_ = spec_.goal != kRandomGoal ? spec_.goal : static_cast<int>((*rng)() % kNumGoals);
  goal_vec_ = goals_[goal_index_];
  SettleHand(model, data);
  start_.tcp_init = TcpCenter(data, sawyer_);
  start_.obj_init = PlaceObjects(model, data, goal_vec_);
}

// Meta-World's _reset_hand: the mocap held at hand_init with the fingers down and the gripper open for 50 env
// steps; the arm joints get gravity compensation as under the mocap controller.
void MetaWorldTask::SettleHand(const mjModel* model, mjData* data) const {
  const int mocap_body = mj_name2id(model, mjOBJ_BODY, sawyer::kMocapBody);
  const int id = model->body_mocapid[mocap_body];
  for (int k = 0; k < 3; ++k) data->mocap_pos[3 * id + k] = spec_.hand_init[k];
  for (int k = 0; k < 4; ++k) data->mocap_quat[4 * id + k] = sawyer::kHandDownQuat[k];
  data->ctrl[sawyer_.left_finger_actuator] = 1.0;    // open
  data->ctrl[sawyer_.right_finger_actuator] = -1.0;
  mj_forward(model, data);
  for (int step = 0; step < kSettleSteps * kFrameSkip; ++step) {
    for (int dof : sawyer_.arm_dof_adr) data->qfrc_applied[dof] = data->qfrc_bias[dof];
    mj_step(model, data);
  }
  mj_forward(model, data);
}

std::string FixedBox(const std::string& name, const Eigen::Vector3d& pos, const Eigen::Vector3d& half,
                     const std::string& attrs) {
  return fmt::format("<geom name=\"{}\" type=\"box\" pos=\"{} {} {}\" size=\"{} {} {}\" contype=\"0\" "
                     "conaffinity=\"3\" {}/>\n", name, pos.x(), pos.y(), pos.z(), half.x(), half.y(), half.z(), attrs);
}

std::string LookAtCamera(const std::string& name, const Eigen::Vector3d& pos, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up, double fovy_deg) {
  const Eigen::Vector3d forward = (target - pos).normalized();
  const Eigen::Vector3d x = forward.cross(up).normalized();
  const Eigen::Vector3d y = x.cross(forward);
  return fmt::format("<camera name=\"{}\" mode=\"fixed\" pos=\"{} {} {}\" xyaxes=\"{:.6f} {:.6f} {:.6f} {:.6f} "
                     "{:.6f} {:.6f}\" fovy=\"{}\"/>\n", name, pos.x(), pos.y(), pos.z(), x.x(), x.y(), x.z(), y.x(),
                     y.y(), y.z(), fovy_deg);
}

void SetFreeJoint(const mjModel* m, mjData* d, int joint, const Eigen::Vector3d& pos, const Eigen::Vector4d& quat) {
  const int q = m->jnt_qposadr[joint];
  const int v = m->jnt_dofadr[joint];
  for (int k = 0; k < 3; ++k) d->qpos[q + k] = pos[k];
  const Eigen::Vector4d u = quat.normalized();
  for (int k = 0; k < 4; ++k) d->qpos[q + 3 + k] = u[k];
  for (int k = 0; k < 6; ++k) d->qvel[v + k] = 0.0;
}

}  // namespace envs::metaworld

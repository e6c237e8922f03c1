#include "methods/tamp/planner.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "envs/core/ik.h"
#include "envs/core/mujoco_util.h"
#include "envs/core/panda.h"
#include "envs/robosuite/rs_geometry.h"
#include "methods/planning/joint_planner.h"
#include "methods/planning/robot_spheres.h"
#include "methods/planning/sim_checker.h"
#include "methods/manipulation/arm_state.h"
#include "methods/manipulation/grasp_spec.h"
#include "methods/manipulation/pose_control.h"

namespace methods::tamp {
namespace {

using manipulation::AxisYaw;
using manipulation::GraspSpec;
using manipulation::GraspSpecFor;
using manipulation::RotZ;
using manipulation::WrapAngle;

constexpr double kWallMargin = 0.015;     // placements keep object and fingers this far inside compartment walls, m
constexpr double kFingerThickness = 0.025; // a finger's reach beyond the grasped width along the closing axis, m
constexpr double kFingerHalfWidth = 0.012; // a finger's half width across the closing axis, m
constexpr double kMaxWristTurn = -1.8;    // hand turns about world z from the reset orientation stay inside
constexpr double kMaxWristTurnUp = 3.2;   //   [kMaxWristTurn, kMaxWristTurnUp] (joint 7's range; scripted README)
constexpr double kLineStepM = 0.01;       // straight segments: one IK point per this distance, m
constexpr double kLineMaxJump = 0.2;      // largest joint change (inf-norm) between two points of a line, rad
constexpr double kLiftSkipM = 0.02;       // lifting: the first 2 cm (object still on its support) are not checked
constexpr double kCheckRes = 0.02;        // joint-space resolution of segment checks, rad
constexpr double kSupportSkipM = 0.015;   // the last 1.5 cm of a bin lowering and the first of the retreat are not
                                          // checked (fingertips near the bin floor), m
constexpr size_t kGraspYaws = 3;          // grasp yaws per height (the smallest hand turns)
constexpr double kGraspRaiseM = 0.005;    // grasp height samples: the spec's, then +5 mm, +10 mm
constexpr double kRestMaxS = 1.0;         // resting prediction: at most this much simulated time, s
constexpr double kRestSpeed = 0.01;       // ... ends once every free object moves slower than this (m/s, rad/s)
constexpr double kPegEngageM = 0.015;     // onto a peg: the ring's origin at least this far below the peg top, m
constexpr int kApproachSettle = 8;        // settling steps at most at the grasp (precision matters) ...
constexpr int kLowerSettle = 3;           // ... and at the release (the object is already over its target)
constexpr int kOpenSteps = 6;             // env steps to open the fingers at most: ends after 3 once the pads are off
                                          // the object (a light bread otherwise rides up with the retreat)
constexpr double kNearMargin = 0.001;     // checker margin for segments that work next to surfaces (approach,
                                          // lower, retreat): fingertips come within mm of floors and pegs, m
constexpr double kIkPosTol = 0.002;       // IK tolerances, m and rad
constexpr double kIkRotTol = 0.02;
constexpr int kIkTries = 3;               // IK calls (each with its own restarts) per key pose
constexpr double kUnreachableM = 0.01;    // an IK call (9 starts) whose best miss is larger: pose out of reach, m

bool IsCompartment(const std::string& region) { return region.rfind("compartment", 0) == 0; }

}  // namespace

const char* AsString(PlanFailure f) {
  switch (f) {
    case PlanFailure::kNone: return "none";
    case PlanFailure::kNoPlan: return "no_plan";
    case PlanFailure::kIk: return "ik";
    case PlanFailure::kMotionPlan: return "motion_plan";
    case PlanFailure::kBudget: return "budget";
  }
  return "?";
}

struct TampPlanner::Impl {
  const envs::Env& env;
  const envs::TaskInfo& task;
  TampConfig config;
  envs::Rng rng;
  uint64_t seed;
  planning::RobotSpheres robot;
  envs::IkSolver ik;
  planning::JointLimits limits;
  std::vector<int> arm_adr;
  envs::DataPtr world;
  Eigen::Matrix3d down_rot;
  Eigen::Vector3d closing_local;
  Eigen::Vector2d base_xy;
  std::chrono::steady_clock::time_point deadline;
  // Failure bookkeeping of one Plan() call.
  int deepest = -1;
  PlanFailure deepest_failure = PlanFailure::kNone;
  int samples_tried = 0;
  std::map<std::string, int> rejects;

  Impl(const envs::Env& e, TampConfig c, uint64_t s)
      : env(e), task(e.task()), config(std::move(c)), rng(s), seed(s), robot(e.model(), e.arm_qpos_adr()),
        ik(e.model()), limits(manipulation::ArmLimits(e)), arm_adr(e.arm_qpos_adr()), world(mj_makeData(e.model())) {
    const mjData* d = env.data();
    Eigen::Matrix3d site_rot;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) site_rot(r, k) = d->site_xmat[9 * env.ee_site_id() + 3 * r + k];
    down_rot = site_rot;
    closing_local = site_rot.transpose() * manipulation::ClosingAxis(env);
    const int base = mj_name2id(env.model(), mjOBJ_BODY, envs::panda::kBaseBody);
    base_xy = Eigen::Vector2d(env.data()->xpos[3 * base], env.data()->xpos[3 * base + 1]);
  }

  int FreeQposAdr(int object) const {
    const int body = task.objects.at(object).body_id;
    const int jnt = env.model()->body_jntadr[body];
    if (jnt < 0) throw std::logic_error(fmt::format("tamp: object '{}' has no free joint", task.objects[object].name));
    return env.model()->jnt_qposadr[jnt];
  }

  void Load(const std::vector<double>& qpos) const {
    std::copy(qpos.begin(), qpos.end(), world->qpos);
    mj_kinematics(env.model(), world.get());
  }
  std::vector<double> WithArm(std::vector<double> qpos, const Eigen::VectorXd& q) const {
    for (size_t i = 0; i < arm_adr.size(); ++i) qpos[arm_adr[i]] = q[i];
    return qpos;
  }
  std::vector<double> WithObject(std::vector<double> qpos, int object, const Eigen::Vector3d& p,
                                 const Eigen::Quaterniond& q) const {
    const int adr = FreeQposAdr(object);
    for (int i = 0; i < 3; ++i) qpos[adr + i] = p[i];
    qpos[adr + 3] = q.w(), qpos[adr + 4] = q.x(), qpos[adr + 5] = q.y(), qpos[adr + 6] = q.z();
    return qpos;
  }
  void ObjectPose(const std::vector<double>& qpos, int object, Eigen::Vector3d* p, Eigen::Quaterniond* q) const {
    const int adr = FreeQposAdr(object);
    *p = Eigen::Vector3d(qpos[adr], qpos[adr + 1], qpos[adr + 2]);
    *q = Eigen::Quaterniond(qpos[adr + 3], qpos[adr + 4], qpos[adr + 5], qpos[adr + 6]).normalized();
  }

  // Half the object's width between the fingers of grasp g: the extent, along the closing axis, of the object's
  // geoms that the fingers' plane (the vertical plane through the grip site along the closing axis) cuts.
  double HalfWidthAtGrasp(const std::vector<double>& qpos, int object, const Grasp& g) const {
    Load(qpos);
    const mjModel* m = env.model();
    const Eigen::Vector3d c = g.hand_rot * closing_local;
    const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(c).normalized();
    double half = 0;
    for (int geom : task.objects.at(object).geom_ids) {
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) R(r, k) = world->geom_xmat[9 * geom + 3 * r + k];
      const Eigen::Vector3d center = Eigen::Map<const Eigen::Vector3d>(world->geom_xpos + 3 * geom) - g.hand_pos;
      const double* size = m->geom_size + 3 * geom;
      Eigen::Vector3d half_ext(size[0], size[1], size[2]);
      if (m->geom_type[geom] == mjGEOM_CYLINDER || m->geom_type[geom] == mjGEOM_CAPSULE) half_ext = {size[0], size[0], size[1]};
      if (m->geom_type[geom] == mjGEOM_SPHERE) half_ext = {size[0], size[0], size[0]};
      auto extent = [&](const Eigen::Vector3d& axis) { return (R.transpose() * axis).cwiseAbs().dot(half_ext); };
      if (std::abs(center.dot(across)) > extent(across)) continue;  // the fingers' plane misses this geom
      half = std::max(half, std::abs(center.dot(c)) + extent(c));
    }
    return half;
  }

  // held >= 0: the fingers are set to finger_half (m per finger, the grasped width) in the checker's copy.
  std::unique_ptr<planning::SimChecker> Checker(const std::vector<double>& qpos, int held, int ignored,
                                               double finger_half = -1, double margin = planning::kMotionMarginM) const {
    Load(qpos);
    if (finger_half >= 0) {
      const mjModel* m = env.model();
      const double f = std::min(envs::panda::kFingerOpen, finger_half);
      world->qpos[m->jnt_qposadr[envs::RequireId(m, mjOBJ_JOINT, envs::panda::kLeftFingerJoint)]] = f;
      world->qpos[m->jnt_qposadr[envs::RequireId(m, mjOBJ_JOINT, envs::panda::kRightFingerJoint)]] = -f;
      mj_kinematics(m, world.get());
    }
    planning::SimCheckerConfig c;
    c.margin_m = margin;
    if (held >= 0) c.held_body = task.objects.at(held).body_id;
    if (ignored >= 0) c.ignored_bodies.push_back(task.objects.at(ignored).body_id);
    return std::make_unique<planning::SimChecker>(robot, world.get(), c);
  }

  void Fail(int k, PlanFailure f, const char* where) {
    ++rejects[where];
    if (k >= deepest) {
      deepest = k;
      deepest_failure = f;
    }
  }
  bool OutOfTime() const { return std::chrono::steady_clock::now() >= deadline; }

  // IK settings: 2 mm / 0.02 rad (a grasp tolerates that; near the reach limit DLS converges slowly to 1 mm).
  static envs::IkOptions IkOptions(int restarts) {
    envs::IkOptions o;
    o.restarts = restarts;
    o.max_iterations = 300;
    o.pos_tolerance = kIkPosTol;
    o.rot_tolerance = kIkRotTol;
    return o;
  }

  // IK for a grip-site pose whose solution passes `checker`.
  bool SolvePose(const Eigen::Vector3d& pos, const Eigen::Matrix3d& rot, const Eigen::VectorXd& seed_q,
                 const planning::CollisionChecker& checker, const std::vector<double>& qpos, Eigen::VectorXd* out) {
    Load(qpos);
    envs::IkTarget target{pos, Eigen::Quaterniond(rot)};
    Eigen::VectorXd s = seed_q;
    for (int t = 0; t < kIkTries; ++t) {
      const envs::IkResult r = ik.Solve(target, s, world.get(), &rng, IkOptions(8));
      if (r && checker.IsValid(r.q)) {
        *out = r.q;
        return true;
      }
      if (!r && r.pos_error > kUnreachableM) return false;  // every restart missed by far: out of reach
      for (int i = 0; i < s.size(); ++i)
        s[i] = std::uniform_real_distribution<double>(limits.lower[i], limits.upper[i])(rng);
    }
    return false;
  }

  // A straight grip-site line from `from` to `to` at orientation rot, as joint waypoints starting at q0 (which
  // must reach `from`); points closer than skip_m to `from` are not collision-checked. With stop_after_m >= 0 a
  // line blocked by a collision after at least that distance ends there (lowering onto a peg until the hand
  // would touch it); *reached gets the last grip-site point. Points closer than skip_end_m to `to` are not
  // checked either (fingertips meet the table or bin floor at a low grasp, as a real grasp does).
  bool StraightPath(const Eigen::VectorXd& q0, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                    const Eigen::Matrix3d& rot, const planning::CollisionChecker& checker,
                    const std::vector<double>& qpos, double skip_m, std::vector<Eigen::VectorXd>* path,
                    double stop_after_m = -1, Eigen::Vector3d* reached = nullptr, double skip_end_m = 0) {
    Load(qpos);
    const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / kLineStepM)));
    path->assign(1, q0);
    if (reached) *reached = from;
    const envs::IkOptions opt = IkOptions(0);
    for (int i = 1; i <= n; ++i) {
      const Eigen::Vector3d p = from + (to - from) * (static_cast<double>(i) / n);
      const envs::IkResult r = ik.Solve(envs::IkTarget{p, Eigen::Quaterniond(rot)}, path->back(), world.get(), &rng, opt);
      if (!r || (r.q - path->back()).cwiseAbs().maxCoeff() > kLineMaxJump) return false;
      if ((p - from).norm() >= skip_m && (to - p).norm() >= skip_end_m - 1e-9 &&
          (!checker.IsValid(r.q) || !planning::SegmentIsValid(checker, path->back(), r.q, kCheckRes)))
        return stop_after_m >= 0 && path->size() > 1 && (p - from).norm() - kLineStepM >= stop_after_m;
      path->push_back(r.q);
      if (reached) *reached = p;
    }
    return true;
  }

  bool Motion(const planning::CollisionChecker& checker, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
              std::vector<Eigen::VectorXd>* path) {
    planning::JointPlannerConfig pc;
    pc.planner = config.planner;
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    pc.time_s = std::max(0.05, std::min(config.motion_time_s, left));
    pc.seed = seed;
    const planning::JointPath jp = planning::PlanJointPathFromContact(checker, limits, start, goal, pc);
    if (jp.status != planning::PlanStatus::kSolved) return false;
    *path = jp.waypoints;
    return true;
  }

  // ---- samplers -------------------------------------------------------------------------------------------
  double ResetClosingYaw() const {
    const Eigen::Vector3d c = down_rot * closing_local;
    return std::atan2(c.y(), c.x());
  }

  std::vector<Grasp> SampleGrasps(const std::vector<double>& qpos, int object, int n) {
    const envs::ObjectInfo& info = task.objects.at(object);
    const GraspSpec& spec = GraspSpecFor(info.name);
    Eigen::Vector3d obj_p;
    Eigen::Quaterniond obj_q;
    ObjectPose(qpos, object, &obj_p, &obj_q);
    Eigen::Vector3d ref = obj_p;
    if (spec.at_handle) {
      Load(qpos);
      const int site = envs::RequireId(env.model(), mjOBJ_SITE, info.name + "_handle_site");
      ref = Eigen::Map<const Eigen::Vector3d>(world->site_xpos + 3 * site);
    }
    // Hand turns about world z that put the closing axis across the object's grasp faces, nearest first.
    const double c0 = ResetClosingYaw();
    std::vector<double> turns;
    if (spec.symmetry == 0) {  // round: any yaw; try the reset yaw, then eighth turns
      for (int k = -4; k <= 4; ++k) turns.push_back(k * M_PI / 4);
    } else {
      const double period = spec.symmetry == 1 ? M_PI : M_PI / 2;
      const double a0 = WrapAngle(AxisYaw(obj_q, spec.symmetry == 1 ? 1 : 0) - c0, period);
      for (int k = -4; k <= 4; ++k) turns.push_back(a0 + k * period);
    }
    turns.erase(std::remove_if(turns.begin(), turns.end(),
                               [](double a) { return a < kMaxWristTurn || a > kMaxWristTurnUp; }),
                turns.end());
    std::stable_sort(turns.begin(), turns.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    // Heights: the spec's grasp height first, then a few mm higher (the fingertips of a low grasp may not clear
    // the table); the kGraspYaws smallest turns at one height before the next height.
    if (turns.size() > kGraspYaws) turns.resize(kGraspYaws);
    std::vector<Grasp> out;
    for (int i = 0; static_cast<int>(out.size()) < n && !turns.empty() && i < 3 * static_cast<int>(turns.size()); ++i) {
      Grasp g;
      const double a = turns[i % turns.size()];
      g.hand_rot = RotZ(a) * down_rot;
      g.hand_pos = ref + Eigen::Vector3d(0, 0, spec.grip_dz + kGraspRaiseM * (i / static_cast<int>(turns.size())));
      g.obj_pos = obj_p;
      g.obj_quat = obj_q;
      g.hover_m = manipulation::PreGraspHeight(spec, obj_p.z(), g.hand_pos.z());
      g.finger_half = HalfWidthAtGrasp(qpos, object, g);
      out.push_back(g);
    }
    return out;
  }

  std::vector<Placement> SamplePlacements(const Grasp& grasp, int object, int region, int n) {
    const envs::ObjectInfo& info = task.objects.at(object);
    const GraspSpec& spec = GraspSpecFor(info.name);
    const envs::RegionInfo& r = task.regions.at(region);
    const Eigen::Vector2d c = r.center_w.head<2>();
    const double hand_turn0 = std::atan2((grasp.hand_rot * closing_local).y(), (grasp.hand_rot * closing_local).x()) -
                              ResetClosingYaw();
    // Object yaw changes to try: none for bins; for a square nut the turns that square it with the peg.
    // Object yaw changes to try: none for bins; on a peg (the hand at the handle, 5-6 cm off the ring's centre)
    // the turns that keep the wrist in range, the hand nearest the robot base first (the pegs are far away);
    // the square nut only by turns that square it with the peg.
    std::vector<double> turns = {0.0};
    if (!IsCompartment(r.name)) {
      turns.clear();
      const double t0 = spec.square ? WrapAngle(-AxisYaw(grasp.obj_quat, 0), M_PI / 2) : 0.0;
      const double step = spec.square ? M_PI / 2 : M_PI / 4;
      for (int k = -8; k <= 8; ++k) {
        const double t = t0 + k * step;
        const double total = WrapAngle(hand_turn0, 2 * M_PI) + t;
        if (total >= kMaxWristTurn && total <= kMaxWristTurnUp) turns.push_back(t);
      }
      const Eigen::Vector3d offset = grasp.hand_pos - grasp.obj_pos;
      auto hand_to_base = [&](double t) { return (c + (RotZ(t) * offset).head<2>() - base_xy).norm(); };
      std::stable_sort(turns.begin(), turns.end(), [&](double a, double b) { return hand_to_base(a) < hand_to_base(b) - 1e-9; });
      if (turns.empty()) return {};
    }
    std::vector<Placement> out;
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < n; ++i) {
      Eigen::Vector2d xy;
      if (IsCompartment(r.name)) {
        // Inside the walls by the object's footprint or the open fingers' extent along x and y (whichever is
        // larger; the fingers reach past the object along the closing axis) plus a margin; between the point
        // nearest the robot base (the far compartments are at the edge of the top grasp's reach) and the centre.
        const Eigen::Vector3d cl = RotZ(turns[i % turns.size()]) * grasp.hand_rot * closing_local;
        const double reach = grasp.finger_half + kFingerThickness;
        const Eigen::Vector2d fp(std::max(spec.footprint, std::abs(cl.x()) * reach + std::abs(cl.y()) * kFingerHalfWidth),
                                 std::max(spec.footprint, std::abs(cl.y()) * reach + std::abs(cl.x()) * kFingerHalfWidth));
        const Eigen::Vector2d inner = (r.half_extent.head<2>() - fp).array() - kWallMargin;
        const Eigen::Vector2d near = base_xy.cwiseMax(c - inner).cwiseMin(c + inner);
        if (i == 0) xy = near;
        else xy = near + Eigen::Vector2d(0.5 * (unit(rng) + 1), 0.5 * (unit(rng) + 1)).cwiseProduct(c - near);
      } else {
        xy = c;  // the ring's centre on the peg axis; later samples jitter by at most 1 mm
        if (i > 0) xy += 0.001 * Eigen::Vector2d(unit(rng), unit(rng));
      }
      const double t = turns[i % turns.size()];
      Placement p;
      const Eigen::Matrix3d turn = RotZ(t);
      p.obj_pos = Eigen::Vector3d(xy.x(), xy.y(), spec.release_z);
      p.obj_quat = Eigen::Quaterniond(turn * grasp.obj_quat.toRotationMatrix()).normalized();
      p.hand_pos = p.obj_pos + turn * (grasp.hand_pos - grasp.obj_pos);
      p.hand_rot = turn * grasp.hand_rot;
      p.raise_m = std::max(0.02, spec.carry_z - spec.release_z);
      // Objects are centred primitives (top = half height): they rest on the bin floor, nuts on the table.
      const double support = IsCompartment(r.name) ? envs::robosuite::BinsGeometry::kFloorTopZ
                                                   : envs::robosuite::PegsGeometry::kTableTopZ;
      p.rest_pos = Eigen::Vector3d(xy.x(), xy.y(), std::min(spec.release_z, support + spec.top));
      out.push_back(p);
    }
    return out;
  }

  // ---- refinement -----------------------------------------------------------------------------------------
  struct Node {
    std::vector<double> qpos;         // world state: arm joints, object poses
    Eigen::VectorXd q;                // arm joints
    int held = -1;
    Grasp grasp;
    std::vector<double> grasp_qpos;   // the world at the grasp (arm at the grasp joints): fixes hand-to-object
  };

  static Segment PathSeg(std::vector<Eigen::VectorXd> path, double gripper, int settle, const char* label,
                         Segment::Check check = Segment::Check::kNone, int object = -1, int region = -1) {
    Segment s;
    s.kind = Segment::Kind::kPath;
    s.path = std::move(path);
    s.gripper = gripper;
    s.settle_steps = settle;
    s.label = label;
    s.check = check;
    s.object = object;
    s.region = region;
    return s;
  }
  static Segment GripSeg(double gripper, int steps, const char* label, Segment::Check check = Segment::Check::kNone,
                         int object = -1) {
    Segment s;
    s.kind = Segment::Kind::kGripper;
    s.gripper = gripper;
    s.steps = steps;
    s.label = label;
    s.check = check;
    s.object = object;
    return s;
  }

  int ObjectIndex(const std::string& name) const {
    for (size_t i = 0; i < task.objects.size(); ++i)
      if (task.objects[i].name == name) return static_cast<int>(i);
    throw std::logic_error(fmt::format("tamp: skeleton names unknown object '{}'", name));
  }
  int RegionIndex(const std::string& name) const {
    for (size_t i = 0; i < task.regions.size(); ++i)
      if (task.regions[i].name == name) return static_cast<int>(i);
    throw std::logic_error(fmt::format("tamp: skeleton names unknown region '{}'", name));
  }

  bool Refine(const std::vector<Action>& skeleton, size_t k, const Node& node, std::vector<Segment>* segments) {
    if (k == skeleton.size()) return true;
    const Action& a = skeleton[k];
    const int ki = static_cast<int>(k);
    if (a.kind == OpKind::kPick) {
      const int o = ObjectIndex(a.object);
      const GraspSpec& spec = GraspSpecFor(a.object);
      const auto free = Checker(node.qpos, -1, -1);
      const auto touch = Checker(node.qpos, -1, o, -1, kNearMargin);
      for (const Grasp& g : SampleGrasps(node.qpos, o, config.samples)) {
        if (OutOfTime()) return Fail(ki, PlanFailure::kBudget, "budget"), false;
        ++samples_tried;
        const Eigen::Vector3d pre = g.hand_pos + Eigen::Vector3d(0, 0, g.hover_m);
        Eigen::VectorXd q_pre;
        std::vector<Eigen::VectorXd> approach, transit, lift;
        if (!SolvePose(pre, g.hand_rot, node.q, *free, node.qpos, &q_pre)) {
          Fail(ki, PlanFailure::kIk, "pick.pregrasp_ik");
          continue;
        }
        if (!StraightPath(q_pre, pre, g.hand_pos, g.hand_rot, *touch, node.qpos, 0.0, &approach, -1, nullptr,
                          spec.at_handle ? 0.0 : kSupportSkipM)) {
          Fail(ki, PlanFailure::kIk, "pick.approach");
          continue;
        }
        const Eigen::VectorXd q_grasp = approach.back();
        Node child;
        child.grasp_qpos = WithArm(node.qpos, q_grasp);
        const auto holding = Checker(child.grasp_qpos, o, -1, g.finger_half);
        const double lift_dz = std::max(0.03, spec.carry_z - g.obj_pos.z());
        if (!StraightPath(q_grasp, g.hand_pos, g.hand_pos + Eigen::Vector3d(0, 0, lift_dz), g.hand_rot, *holding,
                          child.grasp_qpos, kLiftSkipM, &lift)) {
          Fail(ki, PlanFailure::kIk, "pick.lift");
          continue;
        }
        if (!Motion(*free, node.q, q_pre, &transit)) {
          Fail(ki, PlanFailure::kMotionPlan, "pick.transit_mp");
          continue;
        }
        const size_t mark = segments->size();
        segments->push_back(PathSeg(transit, -1, 0, "transit"));
        segments->push_back(PathSeg(approach, -1, kApproachSettle, "approach"));
        segments->back().settle_site = g.hand_pos;
        segments->push_back(GripSeg(1, 14, "close", Segment::Check::kGrasped, o));
        segments->push_back(PathSeg(lift, 1, 0, "lift", Segment::Check::kHeld, o));
        child.q = lift.back();
        child.qpos = WithArm(node.qpos, child.q);
        child.held = o;
        child.grasp = g;
        if (Refine(skeleton, k + 1, child, segments)) return true;
        segments->resize(mark);
      }
      return false;
    }
    if (a.kind == OpKind::kPlace) {
      const int o = ObjectIndex(a.object);
      const int r = RegionIndex(a.region);
      if (node.held != o) throw std::logic_error(fmt::format("tamp: {} without holding {}", a.Name(), a.object));
      const auto holding = Checker(node.grasp_qpos, o, -1, node.grasp.finger_half);
      const auto holding_near = Checker(node.grasp_qpos, o, -1, node.grasp.finger_half, kNearMargin);
      for (const Placement& p : SamplePlacements(node.grasp, o, r, config.samples)) {
        if (OutOfTime()) return Fail(ki, PlanFailure::kBudget, "budget"), false;
        ++samples_tried;
        const Eigen::Vector3d pre = p.hand_pos + Eigen::Vector3d(0, 0, p.raise_m);
        Eigen::VectorXd q_pre;
        std::vector<Eigen::VectorXd> lower, carry, retreat;
        if (!SolvePose(pre, p.hand_rot, node.q, *holding, node.grasp_qpos, &q_pre)) {
          Fail(ki, PlanFailure::kIk, "place.preplace_ik");
          continue;
        }
        // Onto a peg the hand may stop above the release height once the ring is around the peg (the hand and
        // wrist would touch the peg top lower down); the nut then drops down the peg.
        const bool peg = !IsCompartment(task.regions[r].name);
        const double peg_top = task.regions[r].center_w.z() + task.regions[r].half_extent.z();
        const double hand_over_origin = p.hand_pos.z() - p.obj_pos.z();
        const double engaged = peg ? std::max(0.0, pre.z() - (peg_top - kPegEngageM + hand_over_origin)) : -1.0;
        Eigen::Vector3d release = p.hand_pos;
        if (!StraightPath(q_pre, pre, p.hand_pos, p.hand_rot, *holding_near, node.grasp_qpos, 0.0, &lower,
                          peg ? engaged : -1.0, &release, peg ? 0.0 : kSupportSkipM)) {
          Fail(ki, PlanFailure::kIk, "place.lower");
          continue;
        }
        const Eigen::VectorXd q_release = lower.back();
        const std::vector<double> placed = WithArm(WithObject(node.qpos, o, p.rest_pos, p.obj_quat), q_release);
        const auto away = Checker(placed, -1, o, -1, kNearMargin);
        if (!StraightPath(q_release, release, release + Eigen::Vector3d(0, 0, config.retreat_m), p.hand_rot,
                          *away, placed, kSupportSkipM, &retreat)) {
          Fail(ki, PlanFailure::kIk, "place.retreat");
          continue;
        }
        if (!Motion(*holding, node.q, q_pre, &carry)) {
          Fail(ki, PlanFailure::kMotionPlan, "place.carry_mp");
          continue;
        }
        const size_t mark = segments->size();
        segments->push_back(PathSeg(carry, 1, 0, "carry", Segment::Check::kHeld, o));
        segments->push_back(PathSeg(lower, 1, kLowerSettle, "lower", Segment::Check::kHeld, o, r));
        segments->back().settle_site = release;
        segments->push_back(GripSeg(-1, kOpenSteps, "open"));
        segments->back().object = o;
        segments->push_back(PathSeg(retreat, -1, 0, "retreat", Segment::Check::kPlaced, o, r));
        Node child;
        child.q = retreat.back();
        child.qpos = WithArm(placed, child.q);
        if (Refine(skeleton, k + 1, child, segments)) return true;
        segments->resize(mark);
      }
      return false;
    }
    throw std::logic_error(fmt::format("tamp: no samplers for operator {} (robosuite problems use pick and place)",
                                       a.Name()));
  }

  // The current qpos with the free objects where they come to rest: objects still falling or rocking (the nuts
  // start 6 cm above the table) are simulated forward on a scratch copy, the arm held where it is, until every
  // free object is still (at most kRestMaxS of simulated time). The planner has the simulator (privileged).
  std::vector<double> RestingState() const {
    const mjModel* m = env.model();
    envs::DataPtr sim(mj_makeData(m));
    mj_copyData(sim.get(), m, env.data());
    const std::vector<int> dofs = env.arm_dof_adr();
    const std::vector<double> arm_q(env.data()->qpos, env.data()->qpos + m->nq);
    std::vector<int> free_dofs;
    for (size_t i = 0; i < task.objects.size(); ++i) {
      if (!task.objects[i].movable) continue;
      const int jnt = m->body_jntadr[task.objects[i].body_id];
      if (jnt >= 0 && m->jnt_type[jnt] == mjJNT_FREE)
        for (int k = 0; k < 6; ++k) free_dofs.push_back(m->jnt_dofadr[jnt] + k);
    }
    const int max_steps = static_cast<int>(kRestMaxS / m->opt.timestep);
    for (int step = 0; step < max_steps; ++step) {
      double speed = 0;
      for (int d : free_dofs) speed = std::max(speed, std::abs(sim->qvel[d]));
      if (step > 0 && speed < kRestSpeed) break;
      for (size_t i = 0; i < arm_adr.size(); ++i) sim->qpos[arm_adr[i]] = arm_q[arm_adr[i]];
      for (int d : dofs) sim->qvel[d] = 0;
      mj_step(m, sim.get());
    }
    std::vector<double> qpos(env.data()->qpos, env.data()->qpos + m->nq);
    for (size_t i = 0; i < task.objects.size(); ++i) {
      if (!task.objects[i].movable) continue;
      const int adr = FreeQposAdr(static_cast<int>(i));
      for (int k = 0; k < 7; ++k) qpos[adr + k] = sim->qpos[adr + k];
    }
    return qpos;
  }

  TampPlan Plan(std::chrono::steady_clock::time_point until) {
    deadline = until;
    deepest = -1;
    deepest_failure = PlanFailure::kNone;
    samples_tried = 0;
    rejects.clear();
    TampPlan plan;
    const Problem problem = TaskProblem(task, env.GetState());
    const std::vector<std::vector<Action>> skeletons = FindPlans(problem, config.max_skeletons);
    plan.skeletons = static_cast<int>(skeletons.size());
    if (skeletons.empty()) {
      plan.failure = PlanFailure::kNoPlan;
      return plan;
    }
    Node root;
    root.qpos = RestingState();
    root.q = manipulation::ArmJoints(env);
    for (const std::vector<Action>& skeleton : skeletons) {
      std::vector<Segment> segments;
      if (Refine(skeleton, 0, root, &segments)) {
        plan.skeleton = skeleton;
        plan.segments = std::move(segments);
        plan.samples_tried = samples_tried;
        plan.rejects = rejects;
        return plan;
      }
      if (OutOfTime()) break;
    }
    plan.failure = deepest_failure == PlanFailure::kNone ? PlanFailure::kBudget : deepest_failure;
    plan.samples_tried = samples_tried;
    plan.rejects = rejects;
    return plan;
  }
};

TampPlanner::TampPlanner(const envs::Env& env, TampConfig config, uint64_t seed)
    : impl_(std::make_unique<Impl>(env, std::move(config), seed)) {}
TampPlanner::~TampPlanner() = default;

TampPlan TampPlanner::Plan(std::chrono::steady_clock::time_point deadline) { return impl_->Plan(deadline); }

std::vector<Grasp> TampPlanner::SampleGrasps(const mjData* world, int object, int n) {
  const std::vector<double> qpos(world->qpos, world->qpos + impl_->env.model()->nq);
  return impl_->SampleGrasps(qpos, object, n);
}
std::vector<Placement> TampPlanner::SamplePlacements(const Grasp& grasp, int object, int region, int n) {
  return impl_->SamplePlacements(grasp, object, region, n);
}

}  // namespace methods::tamp

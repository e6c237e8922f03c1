#include "methods/scripted/pick_place_script.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "methods/manipulation/arm_state.h"
#include "methods/manipulation/pose_control.h"

namespace methods::scripted {
namespace {

using manipulation::AxisYaw;
using manipulation::ClosingAxis;
using manipulation::GraspSpecFor;
using manipulation::kGripperClose;
using manipulation::kGripperOpen;
using manipulation::PoseAction;
using manipulation::RotationError;
using manipulation::RotZ;
using manipulation::WrapAngle;

constexpr double kTravelZ = 0.985;           // grip-site height for long moves (fingertips clear 0.90 walls, 0.95 pegs), m
constexpr double kTravelXY = 0.05;           // "long move": xy distance above this, m
constexpr double kMaxTurn = 0.45;            // largest commanded hand turn per step while carrying, rad
// Joint 7 (range +-2.8973) turns the downward hand against world yaw; carry turns keep it kWristMargin inside
// its range (the rest of the arm moves it a little on the way).
constexpr double kWristLimit = 2.8973;
constexpr double kWristMargin = 0.3;
constexpr double kGraspWristMargin = 0.6;   // the approach also moves the arm, which turns joint 7 more
constexpr double kApproachWristGain = 1.5;  // joint-7 turn per hand turn while the arm also travels (measured)
constexpr double kRetreatHeight = 0.12;      // rise after releasing, m
constexpr double kReachedPos = 0.012;        // "at the pose", m
constexpr double kReachedRot = 0.10;         // rad
constexpr double kFunnelXY = 0.01;          // descend once the xy error is below this (start sinking at 2x), m
constexpr double kCloseAbove = 0.008;        // start closing this close to the grasp point (fingers take ~2 steps), m
constexpr double kOverTarget = 0.004;        // object origin within this of the place point (xy), m
constexpr double kWallMargin = 0.02;         // keep objects this far inside compartment walls, m
constexpr double kElbowStretched = -0.25;   // joint 4 above this: near full stretch (limit -0.0698), rad
constexpr double kAroundPeg = 0.02;         // nut origin this far below the peg top: its ring is around the peg, m
constexpr double kObjectClearance = 0.02;   // carried object's bottom above other objects' tops, m
constexpr double kSettledStep = 0.002;      // hand moved less than this in the last step: it has stopped, m
constexpr int kCloseSteps = 10;              // at most this many steps closing (a full stroke is 8)
constexpr int kReleaseSteps = 4;
constexpr int kPhaseTimeout = 60;            // any phase: move on after this many steps
constexpr int kLostGraspSteps = 3;           // carried object not held this long: grasp it again

int FindByLabel(const std::vector<envs::ObjectInfo>& objects, const std::string& label) {
  for (size_t i = 0; i < objects.size(); ++i)
    if (std::find(objects[i].labels.begin(), objects[i].labels.end(), label) != objects[i].labels.end())
      return static_cast<int>(i);
  return -1;
}

int FindRegion(const std::vector<envs::RegionInfo>& regions, const std::string& label) {
  for (size_t i = 0; i < regions.size(); ++i)
    if (std::find(regions[i].labels.begin(), regions[i].labels.end(), label) != regions[i].labels.end())
      return static_cast<int>(i);
  return -1;
}

// Where an object's origin should go in a region: a peg's center, or the point of a compartment nearest to
// the robot base (keeps far compartments within the arm's reach) kept off the walls.
Eigen::Vector2d PlacePoint(const envs::Env& env, const envs::RegionInfo& region, double footprint) {
  const Eigen::Vector2d c = region.center_w.head<2>();
  if (region.name.rfind("compartment", 0) != 0) return c;
  const Eigen::Vector2d base = env.robot().base_pos_w.head<2>();
  const Eigen::Vector2d inner = region.half_extent.head<2>().array() - footprint - kWallMargin;
  return base.cwiseMax(c - inner).cwiseMin(c + inner);
}

}  // namespace

PickPlaceScript::PickPlaceScript(const envs::Env& env, const envs::Obs& reset_obs) {
  const envs::TaskInfo& info = env.task();
  for (size_t k = 0; k < info.plan.size(); ++k) {
    if (info.plan[k].condition != "grasp") continue;
    Pick pick;
    pick.object = FindByLabel(info.objects, info.plan[k].region);
    if (pick.object < 0)
      throw std::invalid_argument(fmt::format("scripted: '{}' in {}'s plan names no object", info.plan[k].region, info.name));
    const std::string& name = info.objects[pick.object].name;
    const GraspSpec& spec = GraspSpecFor(name);
    if (spec.at_handle) pick.handle_site = mj_name2id(env.model(), mjOBJ_SITE, (name + "_handle_site").c_str());
    if (k + 1 < info.plan.size() && info.plan[k + 1].condition == "place") {
      const int region = FindRegion(info.regions, info.plan[k + 1].region);
      if (region < 0)
        throw std::invalid_argument(fmt::format("scripted: '{}' in {}'s plan names no region", info.plan[k + 1].region, info.name));
      pick.place = true;
      pick.place_xy = PlacePoint(env, info.regions[region], spec.footprint);
      if (info.regions[region].name.rfind("compartment", 0) != 0)  // a peg: its top
        pick.peg_top_z = info.regions[region].center_w.z() + info.regions[region].half_extent.z();
    }
    picks_.push_back(pick);
  }
  plan_steps_ = static_cast<int>(info.plan.size());
  reset_rot_ = reset_obs.ee_quat_w.toRotationMatrix();
  // The grip site's z axis points from the hand to the fingertips.
  const Eigen::Vector3d approach = reset_rot_.col(2);
  vertical_rot_ = Eigen::Quaterniond::FromTwoVectors(approach, -Eigen::Vector3d::UnitZ()).toRotationMatrix() * reset_rot_;
  const Eigen::Vector2d reset_out = (reset_obs.ee_pos_w.head<2>() - env.robot().base_pos_w.head<2>()).normalized();
  reset_tilt_ = std::acos(std::clamp(-approach.z(), -1.0, 1.0)) * (approach.head<2>().dot(reset_out) >= 0 ? 1.0 : -1.0);
  const Eigen::Vector3d closing = ClosingAxis(env);
  reset_closing_yaw_ = std::atan2(closing.y(), closing.x());
  closing_yaw_prev_ = reset_closing_yaw_;
  base_xy_ = env.robot().base_pos_w.head<2>();
}

// Candidate carry turns of an object with handle yaw `yaw` whose handle should point along `toward`: the
// square nut only turns to square yaws, the round nut to the handle-toward yaw (either way round) or not at all.
std::vector<double> CarryTurnCandidates(const GraspSpec& spec, double yaw, double toward, bool more_picks) {
  if (!spec.handle_to_robot) return {spec.square ? WrapAngle(-yaw, M_PI / 2) : 0.0};  // square nut: nearest square yaw
  std::vector<double> turns;
  if (spec.square) {
    for (int k = -4; k <= 4; ++k) turns.push_back(WrapAngle(-yaw, M_PI / 2) + k * M_PI / 2);
  } else {
    // Last pick: at most a quarter turn. With the handle fully toward the base the grip is nearer, but
    // lowering onto the far peg then jammed the nut on the peg more often (RS-NutRound: 44/50 vs 50/50).
    // With a pick still to come (RS-NutAssembly) the full turn: the arm must leave the peg without being at
    // full stretch, where the OSC stalls (38/50 vs 32/50).
    const double t = WrapAngle(toward - yaw, 2 * M_PI);
    if (more_picks) turns = {0.0, t, t - 2 * M_PI, t + 2 * M_PI};
    else turns = {0.0, std::clamp(t, -M_PI / 2, M_PI / 2)};
  }
  return turns;
}

// How bad a carry turn is: how far the handle ends from `toward`, plus a little per radian turned.
double CarryTurnCost(const GraspSpec& spec, double yaw, double toward, double turn) {
  return (spec.handle_to_robot ? std::abs(WrapAngle(yaw + turn - toward, 2 * M_PI)) : 0.0) + 0.3 * std::abs(turn);
}

double PickPlaceScript::CarryHeight(const envs::Env& env, const Pick& pick) const {
  const envs::TaskInfo& info = env.task();
  const envs::State state = env.GetState();
  const GraspSpec& spec = GraspSpecFor(info.objects[pick.object].name);
  double z = spec.carry_z;
  for (size_t i = 0; i < info.objects.size(); ++i) {
    if (static_cast<int>(i) == pick.object || !info.objects[i].movable) continue;
    const Eigen::Vector3d& p = state.objects[i].pos_w;
    if (p.head<2>().norm() > 2.0) continue;  // parked out of the scene (single-object tasks)
    z = std::max(z, p.z() + GraspSpecFor(info.objects[i].name).top + spec.top + kObjectClearance);
  }
  return z;
}

double PickPlaceScript::Toward(const Pick& pick) const {
  const Eigen::Vector2d to_base = base_xy_ - pick.place_xy;
  return std::atan2(to_base.y(), to_base.x());
}

double PickPlaceScript::ChooseCarryYaw(const envs::Env& env, const Pick& pick, double wrist_q) const {
  const GraspSpec& spec = GraspSpecFor(env.task().objects[pick.object].name);
  const double yaw = AxisYaw(env.GetState().objects[pick.object].quat_w, 0);  // handle direction
  const double toward = Toward(pick);
  // A world-yaw turn of the downward hand by t moves joint 7 by about -t; a turn that would take joint 7 within
  // kWristMargin of its limit is cut short there (round nut) or not taken (square nut: square yaws only).
  const double reach = kWristLimit - kWristMargin;
  std::vector<double> turns = CarryTurnCandidates(spec, yaw, toward, current_ + 1 < picks_.size());
  if (spec.handle_to_robot && !spec.square) {
    const size_t n = turns.size();
    for (size_t i = 0; i < n; ++i) turns.push_back(std::clamp(turns[i], wrist_q - reach, wrist_q + reach));
  }
  double best_turn = turns.front();
  double best_cost = 1e9;
  for (double turn : turns) {
    if (std::abs(wrist_q - turn) > reach + 1e-9) continue;
    const double cost = CarryTurnCost(spec, yaw, toward, turn);
    if (cost < best_cost) {
      best_cost = cost;
      best_turn = turn;
    }
  }
  return yaw + best_turn;
}

// The remaining turn is taken on the unwrapped object yaw, so a chosen turn of more than pi goes the chosen way
// round (wrapping it to the shortest way, as before, turned the hand the other way into joint 7's limit).
Eigen::Matrix3d PickPlaceScript::CarryRotation(const envs::Env& env, const Pick& pick, const Eigen::Vector3d& ee,
                                               double* yaw_error) {
  const GraspSpec& spec = GraspSpecFor(env.task().objects[pick.object].name);
  *yaw_error = 0;
  if (!spec.handle_to_robot && !spec.square) return held_rot_;
  const double yaw = AxisYaw(env.GetState().objects[pick.object].quat_w, 0);
  carry_obj_yaw_ += WrapAngle(yaw - carry_obj_yaw_, 2 * M_PI);
  *yaw_error = carry_yaw_ - carry_obj_yaw_;
  const double step = std::clamp(*yaw_error, -kMaxTurn, kMaxTurn);
  return HandRotation(spec, ee_yaw_rel_ + step, ee);
}

// The reset hand leans reset_tilt_ (~0.13 rad) off vertical with its fingertips away from the base, which puts the grip site
// ~2.6 cm farther out than a vertical hand for the same wrist. Turned by yaw alone, a hand turned half round
// leans toward the base instead and loses ~5 cm of reach: over the far pegs that put the elbow at full stretch.
// Nut carries therefore keep the lean pointing away from the base whatever the yaw.
Eigen::Matrix3d PickPlaceScript::HandRotation(const GraspSpec& spec, double yaw_rel, const Eigen::Vector3d& ee) const {
  if (!spec.handle_to_robot) return RotZ(yaw_rel) * reset_rot_;
  Eigen::Vector2d out = ee.head<2>() - base_xy_;
  out = out.norm() > 1e-6 ? out.normalized() : Eigen::Vector2d::UnitX();
  const Eigen::Vector3d lean(std::sin(reset_tilt_) * out.x(), std::sin(reset_tilt_) * out.y(), -std::cos(reset_tilt_));
  const Eigen::Matrix3d tilt = Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitZ(), lean).toRotationMatrix();
  return tilt * RotZ(yaw_rel) * vertical_rot_;
}

Eigen::Vector3d PickPlaceScript::GraspPoint(const envs::Env& env, const Pick& pick) const {
  const envs::ObjectInfo& object = env.task().objects[pick.object];
  const GraspSpec& spec = GraspSpecFor(object.name);
  Eigen::Vector3d p = env.GetState().objects[pick.object].pos_w;
  if (spec.at_handle) p = Eigen::Map<const Eigen::Vector3d>(env.data()->site_xpos + 3 * pick.handle_site);
  p.z() += spec.grip_dz;
  return p;
}

// The reset orientation turned about world z so the closing axis lies across the object's grasp faces. The
// goal yaw (relative to reset, unwrapped) is chosen once per approach among the equivalent turns (mod the
// faces' period): the one closest to the reset pose, unless its turn would take joint 7 near its limit (a
// world-yaw turn t moves joint 7 by roughly -t), then the one that leaves joint 7 nearest the middle of its
// range. The hand turns there at most kMaxTurn a step, so it goes the chosen way round (after a turned carry
// the wrist can be far from reset, and the shortest rotation would run joint 7 into its limit).
Eigen::Matrix3d PickPlaceScript::GraspRotation(const envs::Env& env, const Pick& pick) {
  const envs::ObjectInfo& object = env.task().objects[pick.object];
  const GraspSpec& spec = GraspSpecFor(object.name);
  if (spec.symmetry == 0) return reset_rot_;
  const Eigen::Quaterniond q = env.GetState().objects[pick.object].quat_w;
  const double face_yaw = AxisYaw(q, spec.symmetry == 1 ? 1 : 0);
  const double period = spec.symmetry == 1 ? M_PI : M_PI / 2;
  const double nearest = WrapAngle(face_yaw - reset_closing_yaw_, period);  // goal yaw relative to reset
  if (!grasp_goal_set_) {
    grasp_goal_set_ = true;
    grasp_goal_ = ChooseGraspGoal(spec, pick, q, nearest, period);
  } else {
    grasp_goal_ += WrapAngle(nearest - grasp_goal_, period);  // follow the object, keeping the chosen way round
  }
  const double step = std::clamp(grasp_goal_ - ee_yaw_rel_, -kMaxTurn, kMaxTurn);
  return RotZ(ee_yaw_rel_ + step) * reset_rot_;
}

double PickPlaceScript::ChooseGraspGoal(const GraspSpec& spec, const Pick& pick, const Eigen::Quaterniond& q,
                                        double nearest, double period) const {
  const auto wrist_end = [&](double goal) { return wrist_q_ - (goal - ee_yaw_rel_); };
  double goal = nearest;
  if (spec.handle_to_robot && pick.place) {
    // Pick the grasp turn whose later carry turn keeps joint 7 inside its range at the place (the two hand
    // yaws that fit the handle leave joint 7 pi apart, so one of them usually allows the full turn).
    const double yaw = AxisYaw(q, 0);
    const double toward = Toward(pick);
    double best = 1e9;
    for (int k = -2; k <= 2; ++k) {
      const double g = nearest + k * period;
      const double wg = wrist_end(g);
      // During the approach the arm's translation turns joint 7 too (measured: up to ~1.5x the hand's turn).
      if (std::abs(wrist_q_ - kApproachWristGain * (g - ee_yaw_rel_)) > kWristLimit - kWristMargin) continue;
      for (double turn : CarryTurnCandidates(spec, yaw, toward, current_ + 1 < picks_.size())) {
        const double wf = wg - turn;
        if (std::abs(wf) > kWristLimit - kGraspWristMargin) continue;
        const double cost = CarryTurnCost(spec, yaw, toward, turn) + 0.1 * std::abs(wf) + 0.1 * std::abs(g);
        if (cost < best) {
          best = cost;
          goal = g;
        }
      }
    }
  } else if (std::abs(wrist_end(nearest)) > kWristLimit - kGraspWristMargin) {
    for (int k = -3; k <= 3; ++k)
      if (std::abs(wrist_end(nearest + k * period)) < std::abs(wrist_end(goal))) goal = nearest + k * period;
  }
  return goal;
}

void PickPlaceScript::Enter(Phase phase) {
  if (phase == Phase::kHover) grasp_goal_set_ = false;
  phase_ = phase;
  phase_steps_ = 0;
}

std::string PickPlaceScript::phase_name() const {
  static const char* const kNames[] = {"hover", "descend", "close", "lift", "carry", "lower", "release", "retreat"};
  if (current_ >= picks_.size()) return "done";
  return fmt::format("{}{}", kNames[static_cast<int>(phase_)], current_);
}

int PickPlaceScript::stages_completed() const {
  return std::min(stages_completed_, plan_steps_);  // a re-grasp after a drop does not count twice
}

Eigen::VectorXd PickPlaceScript::Act(const envs::Env& env, const envs::Obs& obs) {
  if (current_ >= picks_.size()) {
    return PoseAction(obs.ee_pos_w, obs.ee_quat_w.toRotationMatrix(), hold_pos_, held_rot_,
                      picks_.empty() || picks_.back().place ? kGripperOpen : kGripperClose);
  }
  ++phase_steps_;
  const Eigen::Vector3d closing = ClosingAxis(env);
  const double closing_yaw = std::atan2(closing.y(), closing.x());
  ee_yaw_rel_ += WrapAngle(closing_yaw - closing_yaw_prev_, 2 * M_PI);
  closing_yaw_prev_ = closing_yaw;
  wrist_q_ = obs.joint_pos[6];
  const Eigen::VectorXd action = Step(env, obs, picks_[current_]);
  prev_ee_ = obs.ee_pos_w;
  return action;
}

// One step of the current pick: read the scene once, send a pick whose object slipped out back to grasping it,
// then let the phase choose the action (and the next phase).
Eigen::VectorXd PickPlaceScript::Step(const envs::Env& env, const envs::Obs& obs, const Pick& pick) {
  const Now now = Observe(env, obs, pick);
  if (LostGrasp(now.grasped)) {
    Enter(Phase::kHover);
    return PoseAction(now.ee, now.ee_rot, now.ee + Eigen::Vector3d(0, 0, 0.03), now.ee_rot, kGripperOpen);
  }
  switch (phase_) {
    case Phase::kHover: return Hover(env, pick, now);
    case Phase::kDescend: return Descend(env, pick, now);
    case Phase::kClose: return Close(now);
    case Phase::kLift: return Lift(env, pick, now);
    case Phase::kCarry: return Carry(env, pick, now);
    case Phase::kLower: return Lower(pick, now);
    case Phase::kRelease: return Release(now);
    case Phase::kRetreat: return Retreat(now);
  }
  throw std::logic_error(fmt::format("scripted: pick-place phase {} has no step", static_cast<int>(phase_)));
}

PickPlaceScript::Now PickPlaceScript::Observe(const envs::Env& env, const envs::Obs& obs, const Pick& pick) const {
  Now now;
  now.spec = &GraspSpecFor(env.task().objects[pick.object].name);
  now.ee = obs.ee_pos_w;
  now.ee_rot = obs.ee_quat_w.toRotationMatrix();
  now.obj = env.GetState().objects[pick.object].pos_w;
  now.grasped = env.IsGrasped(pick.object);
  now.timeout = phase_steps_ > kPhaseTimeout;
  now.elbow_q = obs.joint_pos[3];
  now.wrist_q = obs.joint_pos[6];
  return now;
}

bool PickPlaceScript::LostGrasp(bool grasped) {
  if (phase_ != Phase::kLift && phase_ != Phase::kCarry && phase_ != Phase::kLower) return false;
  lost_grasp_steps_ = grasped ? 0 : lost_grasp_steps_ + 1;
  return lost_grasp_steps_ >= kLostGraspSteps;
}

// Over the grasp point (fingertips clear of the object top), turned, gripper open; sink as the xy error shrinks.
Eigen::VectorXd PickPlaceScript::Hover(const envs::Env& env, const Pick& pick, const Now& now) {
  const Eigen::Vector3d grasp = GraspPoint(env, pick);
  const Eigen::Matrix3d rot = GraspRotation(env, pick);
  const double xy_error = (grasp - now.ee).head<2>().norm();
  const double sink = std::clamp(1.0 - (xy_error - kFunnelXY) / kFunnelXY, 0.0, 1.0);
  const double hover = manipulation::PreGraspHeight(*now.spec, now.obj.z(), grasp.z());
  Eigen::Vector3d target = grasp + Eigen::Vector3d(0, 0, hover * (1.0 - sink));
  if (xy_error > kTravelXY) {  // far away: travel above walls and pegs, rising first if below that height
    if (now.ee.z() < kTravelZ - kReachedPos) target = Eigen::Vector3d(now.ee.x(), now.ee.y(), kTravelZ);
    else target.z() = std::max(target.z(), kTravelZ);
  }
  if ((xy_error < kFunnelXY && RotationError(rot, now.ee_rot).norm() < kReachedRot) || now.timeout)
    Enter(Phase::kDescend);
  return PoseAction(now.ee, now.ee_rot, target, rot, kGripperOpen);
}

// Straight down onto the grasp point; start closing just above it.
Eigen::VectorXd PickPlaceScript::Descend(const envs::Env& env, const Pick& pick, const Now& now) {
  const Eigen::Vector3d target = GraspPoint(env, pick);
  const Eigen::Matrix3d rot = GraspRotation(env, pick);
  if ((target - now.ee).norm() < kCloseAbove || now.timeout) {
    Enter(Phase::kClose);
    held_rot_ = rot;
    hold_pos_ = target;
  }
  return PoseAction(now.ee, now.ee_rot, target, rot, kGripperOpen);
}

// Close the fingers in place (at least 3 steps, until the object is grasped or kCloseSteps have passed).
Eigen::VectorXd PickPlaceScript::Close(const Now& now) {
  if ((now.grasped && phase_steps_ >= 3) || phase_steps_ >= kCloseSteps) {
    Enter(Phase::kLift);
    lift_start_z_ = now.obj.z();
    lift_counted_ = false;
    lost_grasp_steps_ = 0;
  }
  return PoseAction(now.ee, now.ee_rot, hold_pos_, held_rot_, kGripperClose);
}

// Straight up until the object origin is at carry height; the grasp stage counts once the object rose 1 cm.
Eigen::VectorXd PickPlaceScript::Lift(const envs::Env& env, const Pick& pick, const Now& now) {
  if (!lift_counted_ && now.grasped && now.obj.z() > lift_start_z_ + 0.01) {
    lift_counted_ = true;
    ++stages_completed_;
  }
  if (phase_steps_ == 1) carry_z_ = CarryHeight(env, pick);
  const Eigen::Vector3d target(hold_pos_.x(), hold_pos_.y(), now.ee.z() + carry_z_ - now.obj.z());
  if (pick.place && (now.obj.z() > carry_z_ - 0.015 || now.timeout)) {
    Enter(Phase::kCarry);
    carry_yaw_ = ChooseCarryYaw(env, pick, now.wrist_q);
    carry_obj_yaw_ = AxisYaw(env.GetState().objects[pick.object].quat_w, 0);
  }
  return PoseAction(now.ee, now.ee_rot, target, held_rot_, kGripperClose);
}

// Object origin over the place point at carry height (nuts: handle turned toward the base).
Eigen::VectorXd PickPlaceScript::Carry(const envs::Env& env, const Pick& pick, const Now& now) {
  double yaw_error = 0;
  const Eigen::Matrix3d rot = CarryRotation(env, pick, now.ee, &yaw_error);
  const Eigen::Vector3d target = now.ee + Eigen::Vector3d(pick.place_xy.x() - now.obj.x(),
                                                          pick.place_xy.y() - now.obj.y(), carry_z_ - now.obj.z());
  const double xy_error = (pick.place_xy - now.obj.head<2>()).norm();
  // Over a peg the hand must also have stopped: lowering while still moving out overshot the peg by ~1 cm
  // near the arm's reach, where the OSC then could not pull the hand back.
  const bool settled = pick.peg_top_z <= 0 || (now.ee - prev_ee_).head<2>().norm() < kSettledStep;
  if ((xy_error < kOverTarget && std::abs(yaw_error) < 0.03 && settled) || now.timeout) {
    Enter(Phase::kLower);
    held_rot_ = rot;
  }
  return PoseAction(now.ee, now.ee_rot, target, rot, kGripperClose);
}

// Down to the release height, still centred over the place point.
Eigen::VectorXd PickPlaceScript::Lower(const Pick& pick, const Now& now) {
  const double release_z = now.spec->release_z;
  const Eigen::Vector3d target = now.ee + Eigen::Vector3d(pick.place_xy.x() - now.obj.x(),
                                                          pick.place_xy.y() - now.obj.y(), release_z - now.obj.z());
  // Over a far peg the arm can reach full stretch before the release height (elbow at its limit, where the
  // OSC cannot pull the hand back any more): a nut already around the peg is let go there and drops down it.
  const bool stretched = now.elbow_q > kElbowStretched;
  const bool around_peg = pick.peg_top_z > 0 && now.obj.z() < pick.peg_top_z - kAroundPeg &&
                          (pick.place_xy - now.obj.head<2>()).norm() < kOverTarget;
  if (now.obj.z() < release_z + 0.006 || (stretched && around_peg) || now.timeout) {
    Enter(Phase::kRelease);
    hold_pos_ = now.ee;
  }
  return PoseAction(now.ee, now.ee_rot, target, held_rot_, kGripperClose);
}

// Open in place; the place stage counts after kReleaseSteps.
Eigen::VectorXd PickPlaceScript::Release(const Now& now) {
  if (phase_steps_ >= kReleaseSteps) {
    Enter(Phase::kRetreat);
    ++stages_completed_;
  }
  return PoseAction(now.ee, now.ee_rot, hold_pos_, held_rot_, kGripperOpen);
}

// Straight up, away from the placed object; then the next pick.
Eigen::VectorXd PickPlaceScript::Retreat(const Now& now) {
  const Eigen::Vector3d target = hold_pos_ + Eigen::Vector3d(0, 0, kRetreatHeight);
  if ((target - now.ee).norm() < kReachedPos * 2 || now.timeout) {
    hold_pos_ = target;
    ++current_;
    Enter(Phase::kHover);
  }
  return PoseAction(now.ee, now.ee_rot, target, held_rot_, kGripperOpen);
}

}  // namespace methods::scripted

#include "methods/seq/stage_end.h"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace methods::seq {

std::string AsString(Condition c) {
  switch (c) {
    case Condition::kGrasp: return "grasp";
    case Condition::kPlace: return "place";
    case Condition::kPush: return "push";
    case Condition::kOpen: return "open";
    case Condition::kClose: return "close";
    case Condition::kTurn: return "turn";
  }
  return "unknown";
}

Condition ConditionFromString(const std::string& name) {
  for (Condition c : {Condition::kGrasp, Condition::kPlace, Condition::kPush, Condition::kOpen, Condition::kClose,
                      Condition::kTurn})
    if (AsString(c) == name) return c;
  throw std::invalid_argument(
      fmt::format("unknown stage condition '{}' (valid: grasp, place, push, open, close, turn)", name));
}

bool InsideRegion(const Eigen::Vector3d& p, const Eigen::Vector3d& center, const Eigen::Vector3d& half_extent) {
  return ((p - center).cwiseAbs().array() < half_extent.array()).all();
}

// Risen since the stage began and caged between the fingers, so a toss does not count.
bool GraspHolds(const StageView& v, const StageThresholds& t) {
  return v.object_caged && v.object_pos_w.z() - v.object_start_w.z() > t.grasp_lift_m;
}

// Inside the target region, released (not caged) and the gripper away, as robosuite's in-bin / on-peg tests.
bool PlaceHolds(const StageView& v, const StageThresholds& t) {
  return !v.object_caged && InsideRegion(v.object_pos_w, v.region_center_w, v.region_half_extent) &&
         (v.grip_pos_w - v.object_pos_w).norm() > t.gripper_away_m;
}

bool ConditionReadsObjectPosition(Condition c, bool object_caged) {
  switch (c) {
    case Condition::kGrasp: return object_caged;    // GraspHolds: caged && risen
    case Condition::kPlace: return !object_caged;   // PlaceHolds: !caged && inside && away
    case Condition::kPush: return true;
    case Condition::kOpen: case Condition::kClose: case Condition::kTurn: return false;
  }
  throw std::logic_error("ConditionReadsObjectPosition: unhandled condition");
}

StageEnd ConditionEnd(Condition c, const StageThresholds& t) {
  switch (c) {
    case Condition::kGrasp: return StageEnd([t](const StageView& v) { return GraspHolds(v, t); }, "grasp");
    case Condition::kPlace: return StageEnd([t](const StageView& v) { return PlaceHolds(v, t); }, "place");
    case Condition::kPush:
      return StageEnd([t](const StageView& v) { return (v.object_pos_w - v.object_start_w).head<2>().norm() > t.push_m; },
                      "push");
    case Condition::kOpen: return StageEnd([t](const StageView& v) { return v.joint_angle > t.open_rad; }, "open");
    case Condition::kClose: return StageEnd([t](const StageView& v) { return v.joint_angle < t.close_rad; }, "close");
    case Condition::kTurn:
      return StageEnd([t](const StageView& v) { return std::abs(v.joint_angle - v.joint_start) > t.turn_rad; }, "turn");
  }
  throw std::logic_error("ConditionEnd: unhandled condition");
}

StageEnd Timeout(int steps) {
  if (steps < 1) throw std::invalid_argument(fmt::format("Timeout: steps = {} must be >= 1", steps));
  return StageEnd([steps](const StageView& v) { return v.stage_steps >= steps; }, fmt::format("timeout({})", steps));
}

StageEnd Or(StageEnd a, StageEnd b) {
  const std::string name = fmt::format("or({}, {})", a.name(), b.name());
  return StageEnd([a = std::move(a), b = std::move(b)](const StageView& v) { return a(v) || b(v); }, name);
}

StageEnd And(StageEnd a, StageEnd b) {
  const std::string name = fmt::format("and({}, {})", a.name(), b.name());
  return StageEnd([a = std::move(a), b = std::move(b)](const StageView& v) { return a(v) && b(v); }, name);
}

StageEnd Never() {
  return StageEnd([](const StageView&) { return false; }, "never");
}

}  // namespace methods::seq

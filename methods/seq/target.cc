#include "methods/seq/target.h"

#include <cmath>
#include <limits>

namespace methods::seq {
namespace {

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// Wraps an angle to (-pi/2, pi/2]: a parallel-jaw gripper is symmetric under a half turn.
double WrapHalfTurn(double a) {
  while (a > M_PI / 2) a -= M_PI;
  while (a <= -M_PI / 2) a += M_PI;
  return a;
}

}  // namespace

double YawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q.toRotationMatrix().col(0);
  return std::atan2(x.y(), x.x());
}

namespace {

// Meta-World (envs/metaworld/README.md; the Sawyer's grip site is at the fingertips, the orientation stays the
// mocap's fingers-down one): the grasp pre-poses put the open claws around the grasp point of the scripted oracle
// (methods/scripted/README.md, "Meta-World"), 0.5 to 1.5 cm higher (clear of the table); the place and push
// pre-poses assume that grasp.
ApproachRule MetaWorldRule(const std::string& task, Condition condition) {
  ApproachRule rule;
  if (condition == Condition::kGrasp) {
    if (task == "MW-Assembly" || task == "MW-Disassemble") {
      rule.site_suffix = "_handle_site";  // the wrench's handle
      rule.offset_w = {-0.01, 0, -0.01};
    } else if (task == "MW-Hammer") {
      // The handle 4 cm behind the hammer's origin. At the reset the origin is still in the table (z ~0.008; it
      // rises to ~0.035 in the first 8 steps), so the hand bound (hand z >= 0.05) keeps the tips at z 0.006:
      // the pads (9 cm tall) then span the risen handle.
      rule.offset_w = {-0.04, 0, 0.005};
    } else if (task == "MW-BinPick") {
      const double inf = std::numeric_limits<double>::infinity();  // x, y of the oracle's grasp box
      rule.clamp_w = Eigen::AlignedBox3d(Eigen::Vector3d(-0.19, 0.67, -inf), Eigen::Vector3d(-0.05, 0.73, inf));
    }
  } else if (condition == Condition::kPlace) {
    // The ring (13 cm from the handle along world -x) 4 cm above the peg top; the cube 9 cm over the bin floor.
    if (task == "MW-Assembly") rule.offset_w = {0.12, 0, 0.08};
    if (task == "MW-BinPick") rule.offset_w = {0, 0, 0.09};
  } else if (condition == Condition::kPush && task == "MW-Hammer") {
    // The head (16 cm along +x of the hammer) 11 cm short of the nail in y. The held hammer's origin sits ~3 cm
    // above the tips and its head ~1.5 cm higher still (tilted ~5 deg): tips 3 cm below the nail put the head's
    // centre ~1.5 cm above the nail's (measured: hammer z 0.133 with the tips 0.5 cm below the nail).
    rule.offset_w = {-0.20, -0.11, -0.03};
  }
  return rule;
}

}  // namespace

ApproachRule RuleFor(const std::string& task, Condition condition) {
  if (StartsWith(task, "MW-")) return MetaWorldRule(task, condition);
  ApproachRule rule;
  const bool pick_place = task == "RS-Can" || task == "RS-Milk" || task == "RS-Bread" || task == "RS-Cereal" ||
                          task == "RS-CanBread" || task == "RS-CerealMilk";
  if (condition == Condition::kGrasp) {
    if (task == "RS-Cereal" || task == "RS-CanBread" || task == "RS-CerealMilk") {
      rule.offset_w = {0, 0, 0.08};  // official: object + 0.08 z, "perpendicular top grasp"
      rule.orientation = Orientation::kTopGrasp;
    } else if (StartsWith(task, "RS-Nut")) {
      rule.offset_w = {0, 0, 0.03};  // official: nut handle site + 0.03 z, top grasp
      rule.orientation = Orientation::kTopGrasp;
      rule.site_suffix = "_handle_site";
    } else if (task == "RS-Door") {
      rule.offset_w = {0, 0.10, -0.10};  // official: handle site + [0, 0.10, -0.10], side grasp
      rule.orientation = Orientation::kSideGrasp;
      rule.site_suffix = "_site";  // object "door_handle" -> site "door_handle_site"
    }
  } else if (condition == Condition::kPlace) {
    // Official: bin centre (z 0.80) + 0.125; our region centre is the in-bin box centre (z 0.85): +0.075.
    if (pick_place) rule.offset_w = {0, 0, 0.075};
    // Official: peg body + [-0.065, 0, 0.15]; the peg region centre is the peg body position.
    if (StartsWith(task, "RS-Nut")) rule.offset_w = {-0.065, 0, 0.15};
  }
  return rule;
}

TargetPose ApplyRule(const ApproachRule& rule, const Eigen::Vector3d& target_pos_w, double object_yaw,
                     const Eigen::Quaterniond& reset_ee_quat_w) {
  TargetPose pose;
  pose.pos_w = target_pos_w + rule.offset_w;
  if (!rule.clamp_w.isEmpty()) pose.pos_w = pose.pos_w.cwiseMax(rule.clamp_w.min()).cwiseMin(rule.clamp_w.max());
  switch (rule.orientation) {
    case Orientation::kResetEe:
      pose.quat_w = reset_ee_quat_w;
      break;
    case Orientation::kTopGrasp: {
      const double turn = WrapHalfTurn(object_yaw + M_PI / 2 - YawOf(reset_ee_quat_w));
      pose.quat_w = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * reset_ee_quat_w;
      break;
    }
    case Orientation::kSideGrasp:
      pose.quat_w = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()) * reset_ee_quat_w;
      break;
  }
  pose.quat_w.normalize();
  return pose;
}

}  // namespace methods::seq

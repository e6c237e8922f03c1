#include "methods/scripted/door_script.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "methods/manipulation/arm_state.h"
#include "methods/manipulation/pose_control.h"

namespace methods::scripted {
namespace {

using manipulation::ClosingAxis;
using manipulation::kGripperClose;
using manipulation::kGripperOpen;
using manipulation::PoseAction;
using manipulation::RotationError;
using manipulation::RotZ;

constexpr int kDoor = 0;                 // TaskInfo object: the door (hinge body)
constexpr int kHandle = 1;               // TaskInfo object: the latch with its handle
constexpr double kStandoff = 0.07;       // pre-grasp distance in front of the handle, m
constexpr double kLatchTarget = 1.45;    // turn the latch to this, rad (the hook clears the post at ~1.13)
constexpr double kLatchClear = 1.25;     // start pulling once the latch is past this, rad
constexpr double kHingeStep = 0.15;      // pull toward hinge + this each step, rad
constexpr double kHingeGoal = 0.40;      // the hinge's upper limit, rad
constexpr double kReachedPos = 0.01;     // m
constexpr double kReachedRot = 0.08;     // rad
constexpr int kCloseSteps = 8;
constexpr int kPhaseTimeout = 60;

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.toRotationMatrix();
  t.translation() = p;
  return t;
}

}  // namespace

DoorScript::DoorScript(const envs::Env& env, const envs::Obs& reset_obs) {
  const Eigen::Matrix3d r = reset_obs.ee_quat_w.toRotationMatrix();
  closing_local_ = r.transpose() * ClosingAxis(env);
  approach_local_ = Eigen::Vector3d::UnitZ();  // the grip site's z points from the hand to the fingertips
}

Eigen::Isometry3d DoorScript::SideGrasp(const envs::Env& env, const Eigen::Matrix3d& ee_rot, double standoff) const {
  const mjModel* m = env.model();
  const int site = mj_name2id(m, mjOBJ_SITE, "door_handle_site");
  const Eigen::Vector3d handle = Eigen::Map<const Eigen::Vector3d>(env.data()->site_xpos + 3 * site);
  const Eigen::Quaterniond latch_q = env.GetState().objects[kHandle].quat_w;
  // The handle bar sits on the latch's -y side: -y of the latch frame points from the panel to the robot.
  Eigen::Vector3d toward_robot = -(latch_q.toRotationMatrix().col(1));
  toward_robot.z() = 0;
  toward_robot.normalize();
  const Eigen::Vector3d approach_w = -toward_robot;
  // Close vertically; of +z and -z take the one needing the smaller turn from the current hand.
  Eigen::Matrix3d best;
  double best_angle = 1e9;
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector3d closing_w = sign * Eigen::Vector3d::UnitZ();
    Eigen::Matrix3d world, local;
    world << closing_w, approach_w, closing_w.cross(approach_w);
    local << closing_local_, approach_local_, closing_local_.cross(approach_local_);
    const Eigen::Matrix3d rot = world * local.transpose();
    const double angle = RotationError(rot, ee_rot).norm();
    if (angle < best_angle) {
      best_angle = angle;
      best = rot;
    }
  }
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = best;
  target.translation() = handle + standoff * toward_robot;
  return target;
}

Eigen::Isometry3d DoorScript::LatchPoseAt(const envs::Env& env, double hinge, double latch) const {
  const envs::State state = env.GetState();
  const Eigen::Vector3d hinge_point = state.objects[kDoor].pos_w;
  const Eigen::Isometry3d latch_now = Pose(state.objects[kHandle].pos_w, state.objects[kHandle].quat_w);
  const double dh = hinge - state.joints.at("door_hinge");
  const double dl = latch - state.joints.at("door_latch");
  Eigen::Isometry3d swing = Eigen::Isometry3d::Identity();
  swing.linear() = RotZ(dh);
  swing.translation() = hinge_point - RotZ(dh) * hinge_point;
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.linear() = Eigen::AngleAxisd(dl, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return swing * latch_now * turn;
}

void DoorScript::Enter(Phase phase) {
  phase_ = phase;
  phase_steps_ = 0;
}

Eigen::VectorXd DoorScript::Act(const envs::Env& env, const envs::Obs& obs) {
  ++phase_steps_;
  const Eigen::Vector3d ee = obs.ee_pos_w;
  const Eigen::Matrix3d ee_rot = obs.ee_quat_w.toRotationMatrix();
  const envs::State state = env.GetState();
  const double hinge = state.joints.at("door_hinge");
  const double latch = state.joints.at("door_latch");
  const bool timeout = phase_steps_ > kPhaseTimeout;
  auto go = [&](const Eigen::Isometry3d& t, double gripper) {
    return PoseAction(ee, ee_rot, t.translation(), t.linear(), gripper);
  };
  auto reached = [&](const Eigen::Isometry3d& t) {
    return (t.translation() - ee).norm() < kReachedPos && RotationError(t.linear(), ee_rot).norm() < kReachedRot;
  };
  switch (phase_) {
    case Phase::kPreGrasp: {  // in front of the handle, turned for the side grasp, fingers open
      const Eigen::Isometry3d t = SideGrasp(env, ee_rot, kStandoff);
      if (reached(t) || timeout) Enter(Phase::kApproach);
      return go(t, kGripperOpen);
    }
    case Phase::kApproach: {  // slide the open fingers over the bar
      const Eigen::Isometry3d t = SideGrasp(env, ee_rot, 0.0);
      if ((t.translation() - ee).norm() < 0.006 || timeout) {
        Enter(Phase::kClose);
        hold_ = t;
      }
      return go(t, kGripperOpen);
    }
    case Phase::kClose:
      if ((env.IsGrasped(kHandle) && phase_steps_ >= 3) || phase_steps_ >= kCloseSteps) {
        const Eigen::Isometry3d latch_pose = Pose(state.objects[kHandle].pos_w, state.objects[kHandle].quat_w);
        Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();
        hand.linear() = ee_rot;
        hand.translation() = ee;
        hand_in_latch_ = latch_pose.inverse() * hand;
        ++stages_completed_;
        Enter(Phase::kTurn);
      }
      return go(hold_, kGripperClose);
    case Phase::kTurn: {  // follow the handle as the latch turns
      const Eigen::Isometry3d t = LatchPoseAt(env, hinge, kLatchTarget) * hand_in_latch_;
      if (latch > kLatchClear || timeout) Enter(Phase::kPull);
      return go(t, kGripperClose);
    }
    case Phase::kPull: {  // follow the handle as the door swings open, latch held turned
      const Eigen::Isometry3d t = LatchPoseAt(env, std::min(hinge + kHingeStep, kHingeGoal), kLatchTarget) * hand_in_latch_;
      return go(t, kGripperClose);
    }
    default:
      return go(hold_, kGripperClose);
  }
}

}  // namespace methods::scripted

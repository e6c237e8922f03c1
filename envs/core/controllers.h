// Robot controllers run at every 2 ms substep (tasks.md §2.1): robosuite's OSC_POSE delta controller, the
// Panda gripper's incremental finger command, and a joint-target PD controller for tracking planned paths.
// All read kinematics/dynamics already computed by mj_step1 on `d` (no extra mj_forward), and write d->ctrl.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "envs/core/arm_dynamics.h"

namespace envs {

// OSC_POSE with robosuite's fixed-impedance config: goal set once per env step, torques every substep.
struct OscConfig {
  double kp = 150.0;                    // stiffness, all 6 dims
  double damping_ratio = 1.0;           // kd = 2 sqrt(kp) * damping_ratio
  double max_delta_pos = 0.05;          // m per env step at |a| = 1
  double max_delta_rot = 0.5;           // rad (axis-angle) per env step at |a| = 1
  double nullspace_kp = 10.0;           // posture term toward q_init, kd = 2 sqrt(kp)
};

class OscPoseController {
 public:
  explicit OscPoseController(const ArmIndex& arm, OscConfig config = {}) : arm_(arm), config_(config) {}
  // Sets the goal from the current grip-site pose and a 6-D action in [-1,1] (already clipped):
  // goal_pos = ee + 0.05 a[0:3] (world); goal_R = R(0.5 a[3:6]) * R_ee (world-frame rotation).
  void SetGoal(const mjData* d, const Eigen::Ref<const Vec6>& action);
  // Sets the goal pose directly (world frame).
  void SetGoalPose(const Eigen::Vector3d& pos_w, const Eigen::Matrix3d& rot_w);
  // tau = J^T [Lp F; Lo T] + qfrc_bias + N^T M (kp_n (q_init - q) - kd_n qd), clipped to the motor ranges,
  // written to d->ctrl of the 7 arm motors. Needs mj_step1 (or mj_forward) state on d.
  void ApplyTorques(const mjModel* m, mjData* d, const Vec7& q_init);

  const Eigen::Vector3d& goal_pos() const { return goal_pos_; }
  const Eigen::Matrix3d& goal_rot() const { return goal_rot_; }

 private:
  ArmIndex arm_;
  OscConfig config_;
  Eigen::Vector3d goal_pos_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d goal_rot_ = Eigen::Matrix3d::Identity();
  std::vector<double> jac_scratch_;
};

// Joint-space PD + gravity/Coriolis compensation toward a target: tau = M (kp (q* - q) - kd qd) + qfrc_bias.
struct JointTargetConfig {
  double kp = 400.0;  // 1/s^2 (computed-torque gains: settles in about 0.2 s, 4 env steps)
  double kd = 40.0;   // 1/s  (2 sqrt(kp): critically damped)
};
void ApplyJointTargetTorques(const mjModel* m, mjData* d, const ArmIndex& arm, const Vec7& q_target,
                             const JointTargetConfig& config = {});

// The Panda gripper (robosuite PandaGripper + Manipulator): an internal state s in [-1,1]^2 moves by
// [-1,+1]*0.01*sign(a) every substep; finger targets are bias + weight*s over the actuator ctrlranges.
// +1 closes, -1 opens; s starts at 0 (half open), a full stroke takes 8 env steps.
class GripperController {
 public:
  GripperController(const mjModel* m, int left_actuator, int right_actuator);
  void Reset() { state_ = Eigen::Vector2d::Zero(); }
  // One substep: advance the state by sign(action) and write the finger targets into d->ctrl.
  void ApplySubstep(mjData* d, double action);
  const Eigen::Vector2d& state() const { return state_; }

 private:
  int actuator_[2];
  double bias_[2];
  double weight_[2];
  Eigen::Vector2d state_ = Eigen::Vector2d::Zero();
};

}  // namespace envs

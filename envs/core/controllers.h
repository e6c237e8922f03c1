// Robot controllers run at every 2 ms substep (envs/robosuite/README.md, "Robot and controller"): robosuite's
// OSC_POSE delta controller, the mocap end-effector controllers, the joint-target PD controller for tracking
// planned paths, and the Panda gripper's incremental finger command. All read the kinematics/dynamics mj_step1
// already computed on `d` (no extra mj_forward) and write d->ctrl (or the mocap pose / qfrc_applied).
// Gains come from the robot's RobotSpec (robot.h); sizes from its ArmIndex.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "envs/core/arm_dynamics.h"
#include "envs/core/robot.h"

namespace envs {

// What Step() drives the arm with: set once per env step, applied at every substep.
class ArmController {
 public:
  virtual ~ArmController() = default;
  // Arm dims of Step()'s action it reads (ArmActionDim of its kind).
  virtual int action_dim() const = 0;
  // At reset, after the joints are set and mj_forward ran (the OSC keeps the joints as its posture target).
  virtual void Reset(const mjData* d) = 0;
  // Once per env step, with the arm part of the action (action_dim() entries, already clipped to [-1, 1]).
  virtual void SetAction(const mjModel* m, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& action) = 0;
  // Every substep, after mj_step1.
  virtual void ApplySubstep(const mjModel* m, mjData* d) = 0;
};

// Builds the Step() controller of `kind` for `robot` resolved as `arm` (base_pos_w: where the robot stands, for the
// mocap workspace). Throws std::invalid_argument when the robot does not offer `kind` or lacks what it needs
// (torque motors for the OSC, a mocap body for the mocap controllers).
std::unique_ptr<ArmController> MakeArmController(ControllerKind kind, const RobotSpec& robot, const ArmIndex& arm,
                                                 const Eigen::Vector3d& base_pos_w);

// OSC_POSE with robosuite's fixed-impedance config (RobotSpec::osc), for an arm with torque motors:
// SetAction: goal_pos = ee + max_delta_pos a[0:3] (world); goal_R = R(max_delta_rot a[3:6]) * R_ee (world-frame
// rotation). Each substep: tau = J^T [Lp F; Lo T] + qfrc_bias + N^T M (kp_n (q_init - q) - kd_n qd), clipped to
// the motor ranges, with q_init the joints at Reset. Sizes are fixed for a 7-joint arm (the arithmetic of the
// original Panda code, bit for bit), dynamic otherwise or with dynamic_size (tests compare the two).
std::unique_ptr<ArmController> MakeOscPoseController(const ArmIndex& arm, const OscConfig& config,
                                                     bool dynamic_size = false);

// Mocap end-effector control (RobotSpec::mocap): SetAction moves the mocap body the hand is welded to; with
// `orientation` the action is a 6-D pose delta as the OSC's (the end-effector site's goal = site + max_delta_pos
// a[0:3], R(max_delta_rot a[3:6]) * R_site, converted to the hand's pose), else a 3-D position delta with the
// mocap's orientation kept. With from_hand false the deltas add to the mocap's own pose instead. The mocap
// position stays within base_pos_w + the workspace box. Each substep, passive arm joints get qfrc_applied =
// qfrc_bias (gravity compensation), so the weld alone sets the pose.
std::unique_ptr<ArmController> MakeMocapController(const ArmIndex& arm, const MocapConfig& config, bool orientation,
                                                   const Eigen::Vector3d& base_pos_w);

// Env::StepJointTarget's controller for an arm with torque motors: each substep
// tau = M (kp (q* - q) - kd qd) + qfrc_bias, clipped to the motor ranges.
class JointTargetController {
 public:
  virtual ~JointTargetController() = default;
  virtual void SetTarget(const Eigen::Ref<const Eigen::VectorXd>& q_target) = 0;  // dof() entries
  virtual void ApplySubstep(const mjModel* m, mjData* d) = 0;
};
std::unique_ptr<JointTargetController> MakeJointTargetController(const ArmIndex& arm, const JointTargetConfig& config);

// The Panda gripper (robosuite PandaGripper + Manipulator): an internal state s in [-1,1]^2 moves by
// [-1,+1]*speed*sign(a) every substep; finger targets are bias + weight*s over the actuator ctrlranges.
// +1 closes, -1 opens; s starts at 0 (half open); with speed 0.01 a full stroke takes 8 env steps.
class GripperController {
 public:
  // direct: the state is set to [-a, +a] at once (Meta-World's Sawyer sends the action to its servos).
  GripperController(const mjModel* m, int left_actuator, int right_actuator, double speed = 0.01,
                    bool direct = false);
  void Reset() { state_ = Eigen::Vector2d::Zero(); }
  // One substep: advance the state by sign(action) and write the finger targets into d->ctrl.
  void ApplySubstep(mjData* d, double action);
  const Eigen::Vector2d& state() const { return state_; }

 private:
  int actuator_[2];
  double bias_[2];
  double weight_[2];
  double speed_;
  bool direct_;
  Eigen::Vector2d state_ = Eigen::Vector2d::Zero();
};

}  // namespace envs

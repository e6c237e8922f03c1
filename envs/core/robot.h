// A robot description, apart from the task (dm_control's split): what the robot is made of (arm joints, actuators,
// gripper, the sites and camera a method may ask for), which controllers it offers with their gains, and the
// MJCF that builds it. A task names its robot and controller in RobotPlacement (task.h); envs/core assembles the
// model (model_builder.h), resolves the names (arm_dynamics.h) and drives it (controllers.h, mujoco_env.cc).
// Methods never see this header: they get the resolved RobotInfo through the Env API (envs/env.h).
//
// Robots (envs/README.md, "Robots"): "panda" (robosuite's Panda, torque motors: OSC pose, joint target) and
// "free_hand" (a hand on six passive joints welded to a mocap body: mocap pose / position) and "sawyer"
// (Meta-World's Sawyer: 7 passive joints following a mocap-welded hand; mocap position, 1 cm steps).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace envs {

// The ways an action can drive a robot. Step() uses the task's choice (RobotPlacement::controller);
// Env::StepJointTarget uses kJointTarget.
enum class ControllerKind {
  kOscPose,        // "osc_pose": 6-D world-frame pose delta -> arm torques (robosuite OSC_POSE; needs arm motors)
  kJointTarget,    // "joint_target": joint-space PD + gravity compensation toward a joint target (needs arm motors)
  kMocapPose,      // "mocap_pose": 6-D world-frame pose delta -> the mocap body the hand is welded to
  kMocapPosition,  // "mocap_xyz": 3-D position delta -> the mocap body; its orientation stays as it is
};
const char* AsString(ControllerKind kind);
// Throws std::invalid_argument naming `name` and the valid names.
ControllerKind ControllerFromString(const std::string& name);
// Arm dims of Step()'s action for a controller (the gripper adds one): 6 for the pose deltas, 3 for mocap_xyz.
// Throws std::logic_error for kJointTarget (not a Step() action space).
int ArmActionDim(ControllerKind kind);

// robosuite's OSC_POSE, fixed impedance (envs/robosuite/README.md, "Robot and controller").
struct OscConfig {
  double kp = 150.0;             // stiffness, all 6 dims
  double damping_ratio = 1.0;    // kd = 2 sqrt(kp) * damping_ratio
  double max_delta_pos = 0.05;   // m per env step at |a| = 1
  double max_delta_rot = 0.5;    // rad (axis-angle) per env step at |a| = 1
  double nullspace_kp = 10.0;    // posture term toward the reset joints, kd = 2 sqrt(kp)
};

// Joint-space PD + gravity/Coriolis compensation: tau = M (kp (q* - q) - kd qd) + qfrc_bias.
struct JointTargetConfig {
  double kp = 400.0;  // 1/s^2 (computed-torque gains: settles in about 0.2 s, 4 env steps)
  double kd = 40.0;   // 1/s  (2 sqrt(kp): critically damped)
};

// A mocap controller: once per env step the mocap body (and through the weld, the hand) is sent to a new pose.
struct MocapConfig {
  double max_delta_pos = 0.05;  // m per env step at |a| = 1
  double max_delta_rot = 0.5;   // rad (axis-angle, world frame) per env step at |a| = 1
  // true: the delta is applied to the hand's current pose (like the OSC, and Franka Kitchen's mocap Franka);
  // false: to the mocap's own pose, so commands accumulate (Meta-World's Sawyer).
  bool from_hand = true;
  // The mocap position is clipped to base_pos_w + [workspace_lo, workspace_hi], m.
  Eigen::Vector3d workspace_lo = Eigen::Vector3d::Constant(-1.0);
  Eigen::Vector3d workspace_hi = Eigen::Vector3d::Constant(1.0);
};

// A parallel gripper with two sliding fingers driven by position servos.
struct GripperSpec {
  std::string left_joint, right_joint;        // finger slide joints (opening = left - right qpos)
  std::string left_actuator, right_actuator;  // their position servos (targets span the ctrlranges)
  std::string left_pad, right_pad;            // fingertip pad collision geoms (grasp tests)
  double left_open = 0, right_open = 0;       // joint values fully open, m
  double speed = 0.01;  // command state change per 2 ms substep: a full stroke in 8 env steps (robosuite)
  // true: the action is the command itself, left servo -a and right +a every substep (Meta-World's Sawyer,
  // ctrlranges [-1, 1]); speed is then unused.
  bool direct = false;
};

// Everything envs/core needs to know about a robot, by MuJoCo name.
struct RobotSpec {
  std::string name;          // e.g. "panda"
  std::string root_body;     // every robot geom lies in this subtree (segmentation kSegRobot)
  std::string hand_body;     // the palm; the fingers are bodies below it
  std::string ee_site;       // end-effector (grip) site: observations, IK target, the controllers' frame
  std::string wrist_camera;  // camera on the hand
  std::vector<std::string> arm_joints;  // base to tip: what IK and the planners move
  std::vector<std::string> arm_motors;  // torque motors of arm_joints, same order; empty: passive joints
  std::string mocap_body;    // mocap body welded to the hand; empty: none
  std::vector<double> init_qpos;      // arm joints at reset, before the noise
  double init_noise_sigma = 0;        // Gaussian reset noise per arm joint (rad or m)
  GripperSpec gripper;
  std::vector<ControllerKind> controllers;  // offered; the first is the default action space
  OscConfig osc;
  JointTargetConfig joint_target;
  MocapConfig mocap;
};

// A robot: its description and the MJCF pieces that build it (the model builder places them in one document).
// Robot geoms use contype 2 / conaffinity 1: they touch the scene (default 1/1) but never each other.
class Robot {
 public:
  virtual ~Robot() = default;
  virtual const RobotSpec& spec() const = 0;
  // <default> children: the classes BodyXml uses.
  virtual std::string DefaultXml() const = 0;
  // <worldbody> children: the robot with its base at base_pos_w (world, m), facing +x (at zero joints).
  virtual std::string BodyXml(const Eigen::Vector3d& base_pos_w) const = 0;
  // <actuator> children.
  virtual std::string ActuatorXml() const = 0;
  // <equality> children (the mocap weld), empty when none.
  virtual std::string EqualityXml() const { return ""; }
};

// Registered robot names, sorted.
std::vector<std::string> RobotNames();
// Throws std::invalid_argument naming `name` and the registered robots.
std::unique_ptr<Robot> MakeRobot(const std::string& name);

}  // namespace envs

// The Panda arm + parallel-jaw gripper as MJCF built from primitive geoms (envs/robosuite/README.md, "The
// Panda"): body offsets, joint ranges, damping, armature, frictionloss and inertials of robosuite's Panda, plus the
// Rethink mount. Torque motors on the 7 joints: it offers OSC pose (the default) and joint target.
// Robot geoms use contype 2 / conaffinity 1: they touch the scene (default 1/1) but never each other.
// Internal to envs/ (and its tests): methods see the robot only through envs::RobotInfo.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "envs/core/robot.h"

namespace envs {

// The robot "panda" (robot.h).
std::unique_ptr<Robot> MakePandaRobot();

}  // namespace envs

namespace envs::panda {

inline constexpr const char* kRobotName = "panda";
constexpr int kArmDof = 7;
// Names of the parts other code looks up (MuJoCo names in the assembled model).
inline constexpr const char* kRootBody = "robot0_base";  // mount + arm + gripper subtree (segmentation: robot)
inline constexpr const char* kBaseBody = "robot0_link0";
inline constexpr const char* kHandBody = "robot0_right_hand";
inline constexpr const char* kGripSite = "gripper0_grip_site";
inline constexpr const char* kLeftPadGeom = "gripper0_finger1_pad_collision";
inline constexpr const char* kRightPadGeom = "gripper0_finger2_pad_collision";
inline constexpr const char* kLeftFingerJoint = "gripper0_finger_joint1";
inline constexpr const char* kRightFingerJoint = "gripper0_finger_joint2";
inline constexpr const char* kLeftFingerActuator = "gripper0_finger1_act";
inline constexpr const char* kRightFingerActuator = "gripper0_finger2_act";
inline constexpr const char* kWristCamera = "eye_in_hand";
// Arm joint i (0-based) is named "robot0_joint{i+1}", its torque motor "robot0_torq_j{i+1}".
std::string ArmJointName(int i);
std::string ArmActuatorName(int i);

// Reset configuration q0 (robosuite's init_qpos) and the per-joint Gaussian reset noise.
inline const std::array<double, kArmDof> kInitQpos = {0.0, 0.19635, 0.0, -2.61799, 0.0, 2.94159, 0.78540};
constexpr double kInitNoiseSigma = 0.02;  // rad
constexpr double kFingerOpen = 0.04;       // finger slide travel, m (each finger; total opening 0.08)

// MJCF <body> for the mount + arm + gripper, placed with link0 at base_pos_w (robot faces +x).
std::string RobotBodyXml(const Eigen::Vector3d& base_pos_w);
// MJCF <actuator> children: 7 torque motors (±80 / ±12 N·m) and 2 finger position servos (kp 1000, ±20 N).
std::string RobotActuatorXml();
// MJCF <default> classes used by RobotBodyXml (inside <default>).
std::string RobotDefaultXml();

}  // namespace envs::panda

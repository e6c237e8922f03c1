// Turning a desired grip-site pose into an OSC_POSE delta action (an action of 1 moves the controller's goal by
// 0.05 m or 0.5 rad: envs/core/controllers.h, OscConfig), plus the small rotation helpers that scripted motions
// share (the scripted oracle, saycan's primitives, tamp's samplers). Pure math: no MuJoCo, no Env.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace methods::manipulation {

constexpr double kMaxStepPos = 0.05;  // OscConfig::max_delta_pos, m per action unit
constexpr double kMaxStepRot = 0.5;   // OscConfig::max_delta_rot, rad per action unit
constexpr double kGripperClose = 1.0;  // gripper action that closes the fingers
constexpr double kGripperOpen = -1.0;  // gripper action that opens them

// World-frame axis-angle vector of the rotation that takes `current` to `target` (target = R(v) current).
Eigen::Vector3d RotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current);

// The 7-D action whose OSC goal is (target_pos, target_rot), shrunk uniformly (direction kept) where it
// exceeds the per-step limits; gripper in [-1, 1] (+1 closes).
Eigen::VectorXd PoseAction(const Eigen::Vector3d& ee_pos, const Eigen::Matrix3d& ee_rot, const Eigen::Vector3d& target_pos,
                           const Eigen::Matrix3d& target_rot, double gripper);

// `angle` wrapped into [-period/2, period/2).
double WrapAngle(double angle, double period);

// Rotation by `yaw` about world z.
Eigen::Matrix3d RotZ(double yaw);

// Yaw of a body's local axis `axis` (0 = x, 1 = y) projected on the world xy plane.
double AxisYaw(const Eigen::Quaterniond& body_quat, int axis);

}  // namespace methods::manipulation

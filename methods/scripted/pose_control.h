// Turning a desired grip-site pose into an OSC_POSE delta action (tasks.md §2.1: a = 1 moves the goal 0.05 m or
// 0.5 rad), plus the small rotation helpers the scripts share. Pure math: no MuJoCo, no Env.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace methods::scripted {

constexpr double kMaxStepPos = 0.05;  // OSC output_max, m per action unit
constexpr double kMaxStepRot = 0.5;   // OSC output_max, rad per action unit
constexpr double kGripperClose = 1.0;
constexpr double kGripperOpen = -1.0;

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

}  // namespace methods::scripted

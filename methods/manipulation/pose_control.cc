#include "methods/manipulation/pose_control.h"

#include <algorithm>
#include <cmath>

namespace methods::manipulation {

Eigen::Vector3d RotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.axis() * aa.angle();
}

Eigen::VectorXd PoseAction(const Eigen::Vector3d& ee_pos, const Eigen::Matrix3d& ee_rot, const Eigen::Vector3d& target_pos,
                           const Eigen::Matrix3d& target_rot, double gripper) {
  Eigen::Vector3d dp = (target_pos - ee_pos) / kMaxStepPos;
  Eigen::Vector3d dr = RotationError(target_rot, ee_rot) / kMaxStepRot;
  if (dp.cwiseAbs().maxCoeff() > 1) dp /= dp.cwiseAbs().maxCoeff();
  if (dr.cwiseAbs().maxCoeff() > 1) dr /= dr.cwiseAbs().maxCoeff();
  Eigen::VectorXd action(7);
  action << dp, dr, std::clamp(gripper, -1.0, 1.0);
  return action;
}

double WrapAngle(double angle, double period) {
  const double half = period / 2;
  double a = std::fmod(angle + half, period);
  if (a < 0) a += period;
  return a - half;
}

Eigen::Matrix3d RotZ(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

double AxisYaw(const Eigen::Quaterniond& body_quat, int axis) {
  const Eigen::Vector3d a = body_quat.toRotationMatrix().col(axis);
  return std::atan2(a.y(), a.x());
}

}  // namespace methods::manipulation

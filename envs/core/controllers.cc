#include "envs/core/controllers.h"

#include <mujoco/mujoco.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace envs {
namespace {

// Inverse of a symmetric PSD matrix; falls back to an eigen-decomposition pseudo-inverse (robosuite uses
// pinv) when the fast Cholesky fails near singular configurations.
template <int N>
Eigen::Matrix<double, N, N> SymmetricPseudoInverse(const Eigen::Matrix<double, N, N>& a) {
  Eigen::LLT<Eigen::Matrix<double, N, N>> llt(a);
  if (llt.info() == Eigen::Success) {
    const double min_diag = llt.matrixLLT().diagonal().minCoeff();
    if (min_diag > 1e-6) return llt.solve(Eigen::Matrix<double, N, N>::Identity());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(a);
  Eigen::Matrix<double, N, 1> inv = eig.eigenvalues();
  const double cutoff = 1e-9 * std::max(1.0, inv.cwiseAbs().maxCoeff());
  for (int i = 0; i < N; ++i) inv[i] = std::abs(inv[i]) > cutoff ? 1.0 / inv[i] : 0.0;
  return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Matrix3d SiteRotation(const mjData* d, int site) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
}

void WriteClippedTorques(const mjModel* m, mjData* d, const ArmIndex& arm, const Vec7& tau) {
  for (int i = 0; i < panda::kArmDof; ++i) {
    const int a = arm.actuator_id[i];
    d->ctrl[a] = std::clamp(tau[i], m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
  }
}

Vec7 ArmBias(const mjData* d, const ArmIndex& arm) {
  Vec7 b;
  for (int i = 0; i < panda::kArmDof; ++i) b[i] = d->qfrc_bias[arm.dof_adr[i]];
  return b;
}

}  // namespace

void OscPoseController::SetGoal(const mjData* d, const Eigen::Ref<const Vec6>& action) {
  const Eigen::Vector3d ee = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * arm_.site_id);
  goal_pos_ = ee + config_.max_delta_pos * action.head<3>();
  const Eigen::Vector3d rotvec = config_.max_delta_rot * action.tail<3>();
  const double angle = rotvec.norm();
  const Eigen::Matrix3d r_ee = SiteRotation(d, arm_.site_id);
  goal_rot_ = angle > 0 ? Eigen::Matrix3d(Eigen::AngleAxisd(angle, rotvec / angle) * r_ee) : r_ee;
}

void OscPoseController::SetGoalPose(const Eigen::Vector3d& pos_w, const Eigen::Matrix3d& rot_w) {
  goal_pos_ = pos_w;
  goal_rot_ = rot_w;
}

void OscPoseController::ApplyTorques(const mjModel* m, mjData* d, const Vec7& q_init) {
  Mat67 jac;
  ArmSiteJacobian(m, d, arm_, &jac_scratch_, &jac);
  Mat7 mass;
  ArmMassMatrix(m, d, arm_, &mass);
  const Mat7 mass_inv = mass.llt().solve(Mat7::Identity());
  const Vec7 q = ArmQpos(d, arm_);
  const Vec7 qd = ArmQvel(d, arm_);

  // Task-space PD in world frame (unit-mass dynamics after the Lambda scaling).
  const double kp = config_.kp;
  const double kd = 2.0 * std::sqrt(kp) * config_.damping_ratio;
  const Vec6 twist = jac * qd;
  const Eigen::Vector3d ee = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * arm_.site_id);
  const Eigen::Vector3d pos_err = goal_pos_ - ee;
  const Eigen::Vector3d ori_err = OrientationError(goal_rot_, SiteRotation(d, arm_.site_id));
  const Eigen::Vector3d force = kp * pos_err - kd * twist.head<3>();
  const Eigen::Vector3d torque = kp * ori_err - kd * twist.tail<3>();

  // Operational-space inertias, uncoupled position / orientation (robosuite uncouple_pos_ori=True).
  const Eigen::Matrix<double, 7, 6> mi_jt = mass_inv * jac.transpose();
  const Eigen::Matrix<double, 6, 6> lambda_inv = jac * mi_jt;
  const Eigen::Matrix3d lambda_pos = SymmetricPseudoInverse<3>(lambda_inv.topLeftCorner<3, 3>());
  const Eigen::Matrix3d lambda_ori = SymmetricPseudoInverse<3>(lambda_inv.bottomRightCorner<3, 3>());
  const Eigen::Matrix<double, 6, 6> lambda_full = SymmetricPseudoInverse<6>(lambda_inv);
  Vec6 wrench;
  wrench << lambda_pos * force, lambda_ori * torque;

  // Nullspace posture term: N = I - Jbar J with the dynamically consistent inverse Jbar = M^-1 J^T Lambda.
  const Mat7 nullspace = Mat7::Identity() - (mi_jt * lambda_full) * jac;
  const double kd_null = 2.0 * std::sqrt(config_.nullspace_kp);
  const Vec7 posture = mass * (config_.nullspace_kp * (q_init - q) - kd_null * qd);

  const Vec7 tau = jac.transpose() * wrench + ArmBias(d, arm_) + nullspace.transpose() * posture;
  WriteClippedTorques(m, d, arm_, tau);
}

void ApplyJointTargetTorques(const mjModel* m, mjData* d, const ArmIndex& arm, const Vec7& q_target,
                             const JointTargetConfig& config) {
  Mat7 mass;
  ArmMassMatrix(m, d, arm, &mass);
  const Vec7 accel = config.kp * (q_target - ArmQpos(d, arm)) - config.kd * ArmQvel(d, arm);
  WriteClippedTorques(m, d, arm, mass * accel + ArmBias(d, arm));
}

GripperController::GripperController(const mjModel* m, int left_actuator, int right_actuator) {
  actuator_[0] = left_actuator;
  actuator_[1] = right_actuator;
  for (int i = 0; i < 2; ++i) {
    const double lo = m->actuator_ctrlrange[2 * actuator_[i]];
    const double hi = m->actuator_ctrlrange[2 * actuator_[i] + 1];
    bias_[i] = 0.5 * (hi + lo);
    weight_[i] = 0.5 * (hi - lo);
  }
}

void GripperController::ApplySubstep(mjData* d, double action) {
  constexpr double kSpeed = 0.01;  // state change per substep (robosuite PandaGripper.speed)
  const double sign = action > 0 ? 1.0 : (action < 0 ? -1.0 : 0.0);
  state_[0] = std::clamp(state_[0] - kSpeed * sign, -1.0, 1.0);
  state_[1] = std::clamp(state_[1] + kSpeed * sign, -1.0, 1.0);
  for (int i = 0; i < 2; ++i) d->ctrl[actuator_[i]] = bias_[i] + weight_[i] * state_[i];
}

}  // namespace envs

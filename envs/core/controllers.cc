#include "envs/core/controllers.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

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

void WriteClippedTorques(const mjModel* m, mjData* d, const ArmIndex& arm,
                         const Eigen::Ref<const Eigen::VectorXd>& tau) {
  for (int i = 0; i < arm.dof(); ++i) {
    const int a = arm.motor_id[i];
    d->ctrl[a] = std::clamp(tau[i], m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
  }
}

void RequireMotors(const ArmIndex& arm, const char* controller) {
  if (arm.motor_id.size() != arm.qpos_adr.size() || arm.motor_id.empty())
    throw std::invalid_argument(fmt::format("controller '{}' needs a torque motor on every arm joint", controller));
}

// N: the arm's joint count at compile time (7: the Panda's fixed-size arithmetic), or Eigen::Dynamic.
template <int N>
class OscPose final : public ArmController {
 public:
  using VecN = Eigen::Matrix<double, N, 1>;
  using MatN = Eigen::Matrix<double, N, N>;

  OscPose(const ArmIndex& arm, const OscConfig& config) : arm_(arm), config_(config), n_(arm.dof()), q_init_(n_) {
    q_init_.setZero();
  }
  int action_dim() const override { return 6; }
  void Reset(const mjData* d) override { ArmQpos(d, arm_, q_init_); }

  void SetAction(const mjModel*, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& action) override {
    const Vec6 a = action;
    const Eigen::Vector3d ee = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * arm_.site_id);
    goal_pos_ = ee + config_.max_delta_pos * a.head<3>();
    const Eigen::Vector3d rotvec = config_.max_delta_rot * a.tail<3>();
    const double angle = rotvec.norm();
    const Eigen::Matrix3d r_ee = SiteRotation(d, arm_.site_id);
    goal_rot_ = angle > 0 ? Eigen::Matrix3d(Eigen::AngleAxisd(angle, rotvec / angle) * r_ee) : r_ee;
  }

  void ApplySubstep(const mjModel* m, mjData* d) override {
    Eigen::Matrix<double, 6, N> jac(6, n_);
    ArmSiteJacobian(m, d, arm_, &jac_scratch_, jac);
    MatN mass(n_, n_);
    ArmMassMatrix(m, d, arm_, mass);
    const MatN mass_inv = mass.llt().solve(MatN::Identity(n_, n_));
    VecN q(n_), qd(n_), bias(n_);
    ArmQpos(d, arm_, q);
    ArmQvel(d, arm_, qd);
    ArmBias(d, arm_, bias);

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
    const Eigen::Matrix<double, N, 6> mi_jt = mass_inv * jac.transpose();
    const Eigen::Matrix<double, 6, 6> lambda_inv = jac * mi_jt;
    const Eigen::Matrix3d lambda_pos = SymmetricPseudoInverse<3>(lambda_inv.topLeftCorner<3, 3>());
    const Eigen::Matrix3d lambda_ori = SymmetricPseudoInverse<3>(lambda_inv.bottomRightCorner<3, 3>());
    const Eigen::Matrix<double, 6, 6> lambda_full = SymmetricPseudoInverse<6>(lambda_inv);
    Vec6 wrench;
    wrench << lambda_pos * force, lambda_ori * torque;

    // Nullspace posture term: N = I - Jbar J with the dynamically consistent inverse Jbar = M^-1 J^T Lambda.
    const MatN nullspace = MatN::Identity(n_, n_) - (mi_jt * lambda_full) * jac;
    const double kd_null = 2.0 * std::sqrt(config_.nullspace_kp);
    const VecN posture = mass * (config_.nullspace_kp * (q_init_ - q) - kd_null * qd);

    const VecN tau = jac.transpose() * wrench + bias + nullspace.transpose() * posture;
    WriteClippedTorques(m, d, arm_, tau);
  }

 private:
  ArmIndex arm_;
  OscConfig config_;
  int n_;
  VecN q_init_;
  Eigen::Vector3d goal_pos_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d goal_rot_ = Eigen::Matrix3d::Identity();
  std::vector<double> jac_scratch_;
};

template <int N>
class JointTarget final : public JointTargetController {
 public:
  using VecN = Eigen::Matrix<double, N, 1>;
  using MatN = Eigen::Matrix<double, N, N>;

  JointTarget(const ArmIndex& arm, const JointTargetConfig& config)
      : arm_(arm), config_(config), n_(arm.dof()), target_(n_) {
    target_.setZero();
  }
  void SetTarget(const Eigen::Ref<const Eigen::VectorXd>& q_target) override { target_ = q_target; }
  void ApplySubstep(const mjModel* m, mjData* d) override {
    MatN mass(n_, n_);
    ArmMassMatrix(m, d, arm_, mass);
    VecN q(n_), qd(n_), bias(n_);
    ArmQpos(d, arm_, q);
    ArmQvel(d, arm_, qd);
    ArmBias(d, arm_, bias);
    const VecN accel = config_.kp * (target_ - q) - config_.kd * qd;
    const VecN tau = mass * accel + bias;
    WriteClippedTorques(m, d, arm_, tau);
  }

 private:
  ArmIndex arm_;
  JointTargetConfig config_;
  int n_;
  VecN target_;
};

class Mocap final : public ArmController {
 public:
  Mocap(const ArmIndex& arm, const MocapConfig& config, bool orientation, const Eigen::Vector3d& base_pos_w)
      : arm_(arm), config_(config), orientation_(orientation), lo_(base_pos_w + config.workspace_lo),
        hi_(base_pos_w + config.workspace_hi) {}
  int action_dim() const override { return orientation_ ? 6 : 3; }
  void Reset(const mjData*) override {}

  void SetAction(const mjModel*, mjData* d, const Eigen::Ref<const Eigen::VectorXd>& action) override {
    double* mocap_pos = d->mocap_pos + 3 * arm_.mocap_id;
    double* mocap_quat = d->mocap_quat + 4 * arm_.mocap_id;
    const Eigen::Quaterniond mocap_rot(mocap_quat[0], mocap_quat[1], mocap_quat[2], mocap_quat[3]);
    const Eigen::Vector3d dp = config_.max_delta_pos * action.head<3>();
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    if (orientation_) {
      const Eigen::Vector3d rotvec = config_.max_delta_rot * action.segment<3>(3);
      if (rotvec.norm() > 0) turn = Eigen::AngleAxisd(rotvec.norm(), rotvec.normalized()).toRotationMatrix();
    }
    Eigen::Vector3d pos;
    Eigen::Matrix3d rot;
    if (config_.from_hand) {
      // The end-effector site's goal, then the hand pose that puts the site there (site fixed in the hand).
      const Eigen::Vector3d hand_pos = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * arm_.hand_body);
      const Eigen::Matrix3d hand_rot =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * arm_.hand_body);
      const Eigen::Vector3d site_pos = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * arm_.site_id);
      const Eigen::Vector3d site_in_hand = hand_rot.transpose() * (site_pos - hand_pos);
      rot = orientation_ ? Eigen::Matrix3d(turn * hand_rot) : mocap_rot.toRotationMatrix();
      pos = site_pos + dp - rot * site_in_hand;
    } else {
      pos = Eigen::Map<const Eigen::Vector3d>(mocap_pos) + dp;
      rot = turn * mocap_rot.toRotationMatrix();
    }
    pos = pos.cwiseMax(lo_).cwiseMin(hi_);
    const Eigen::Quaterniond q(rot);
    for (int k = 0; k < 3; ++k) mocap_pos[k] = pos[k];
    mocap_quat[0] = q.w(), mocap_quat[1] = q.x(), mocap_quat[2] = q.y(), mocap_quat[3] = q.z();
  }

  void ApplySubstep(const mjModel*, mjData* d) override {
    if (!arm_.motor_id.empty()) return;
    for (int i = 0; i < arm_.dof(); ++i) d->qfrc_applied[arm_.dof_adr[i]] = d->qfrc_bias[arm_.dof_adr[i]];
  }

 private:
  ArmIndex arm_;
  MocapConfig config_;
  bool orientation_;
  Eigen::Vector3d lo_, hi_;
};

}  // namespace

std::unique_ptr<ArmController> MakeOscPoseController(const ArmIndex& arm, const OscConfig& config, bool dynamic_size) {
  RequireMotors(arm, "osc_pose");
  if (arm.dof() == 7 && !dynamic_size) return std::make_unique<OscPose<7>>(arm, config);
  return std::make_unique<OscPose<Eigen::Dynamic>>(arm, config);
}

std::unique_ptr<ArmController> MakeMocapController(const ArmIndex& arm, const MocapConfig& config, bool orientation,
                                                   const Eigen::Vector3d& base_pos_w) {
  if (arm.mocap_id < 0) throw std::invalid_argument("a mocap controller needs a robot with a mocap body");
  return std::make_unique<Mocap>(arm, config, orientation, base_pos_w);
}

std::unique_ptr<JointTargetController> MakeJointTargetController(const ArmIndex& arm, const JointTargetConfig& config) {
  RequireMotors(arm, "joint_target");
  if (arm.dof() == 7) return std::make_unique<JointTarget<7>>(arm, config);
  return std::make_unique<JointTarget<Eigen::Dynamic>>(arm, config);
}

std::unique_ptr<ArmController> MakeArmController(ControllerKind kind, const RobotSpec& robot, const ArmIndex& arm,
                                                 const Eigen::Vector3d& base_pos_w) {
  if (std::find(robot.controllers.begin(), robot.controllers.end(), kind) == robot.controllers.end())
    throw std::invalid_argument(fmt::format("robot '{}' does not offer controller '{}'", robot.name, AsString(kind)));
  switch (kind) {
    case ControllerKind::kOscPose: return MakeOscPoseController(arm, robot.osc);
    case ControllerKind::kMocapPose: return MakeMocapController(arm, robot.mocap, true, base_pos_w);
    case ControllerKind::kMocapPosition: return MakeMocapController(arm, robot.mocap, false, base_pos_w);
    case ControllerKind::kJointTarget: break;
  }
  throw std::invalid_argument(fmt::format("robot '{}': '{}' is not an action space of Step() (it drives "
                                          "StepJointTarget)", robot.name, AsString(kind)));
}

GripperController::GripperController(const mjModel* m, int left_actuator, int right_actuator, double speed,
                                     bool direct)
    : speed_(speed), direct_(direct) {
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
  if (direct_) {
    state_ = Eigen::Vector2d(-std::clamp(action, -1.0, 1.0), std::clamp(action, -1.0, 1.0));
  } else {
    const double sign = action > 0 ? 1.0 : (action < 0 ? -1.0 : 0.0);
    state_[0] = std::clamp(state_[0] - speed_ * sign, -1.0, 1.0);
    state_[1] = std::clamp(state_[1] + speed_ * sign, -1.0, 1.0);
  }
  for (int i = 0; i < 2; ++i) d->ctrl[actuator_[i]] = bias_[i] + weight_[i] * state_[i];
}

}  // namespace envs

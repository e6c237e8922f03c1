#include "envs/core/ik.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <Eigen/Cholesky>
#include <limits>
#include <stdexcept>

namespace envs {

const char* AsString(IkStatus status) {
  switch (status) {
    case IkStatus::kSuccess: return "success";
    case IkStatus::kNotConverged: return "not_converged";
  }
  return "unknown";
}

IkSolver::IkSolver(const mjModel* model) : model_(model), scratch_(mj_makeData(model)), arm_(ResolveArm(model)) {
  for (int i = 0; i < panda::kArmDof; ++i) {
    const int joint = model->dof_jntid[arm_.dof_adr[i]];
    lower_[i] = model->jnt_range[2 * joint];
    upper_[i] = model->jnt_range[2 * joint + 1];
  }
}

void IkSolver::SetArm(const Vec7& q) {
  for (int i = 0; i < panda::kArmDof; ++i) scratch_->qpos[arm_.qpos_adr[i]] = q[i];
  mj_kinematics(model_, scratch_.get());
  mj_comPos(model_, scratch_.get());
}

Eigen::Isometry3d IkSolver::SitePose(const Eigen::VectorXd& q, const mjData* reference) {
  if (q.size() != panda::kArmDof) throw std::invalid_argument(fmt::format("IK: q has {} entries, expected 7", q.size()));
  mju_copy(scratch_->qpos, reference->qpos, model_->nq);
  SetArm(q);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(scratch_->site_xmat + 9 * arm_.site_id);
  t.translation() = Eigen::Map<const Eigen::Vector3d>(scratch_->site_xpos + 3 * arm_.site_id);
  return t;
}

Vec7 IkSolver::Descend(const IkTarget& target, Vec7 q, const IkOptions& options, double* pos_err,
                       double* rot_err, int* iterations) {
  const bool with_rot = target.quat_w.has_value();
  const Eigen::Matrix3d goal_rot = with_rot ? target.quat_w->normalized().toRotationMatrix() : Eigen::Matrix3d::Identity();
  for (int it = 0;; ++it) {
    SetArm(q);
    const Eigen::Vector3d pos = Eigen::Map<const Eigen::Vector3d>(scratch_->site_xpos + 3 * arm_.site_id);
    const Eigen::Matrix3d rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(scratch_->site_xmat + 9 * arm_.site_id);
    Vec6 err = Vec6::Zero();
    err.head<3>() = target.pos_w - pos;
    if (with_rot) err.tail<3>() = OrientationError(goal_rot, rot);
    *pos_err = err.head<3>().norm();
    *rot_err = with_rot ? Eigen::AngleAxisd(goal_rot * rot.transpose()).angle() : 0.0;
    if ((*pos_err < options.pos_tolerance && *rot_err < options.rot_tolerance) || it >= options.max_iterations) {
      return q;
    }
    ++*iterations;
    Mat67 jac;
    ArmSiteJacobian(model_, scratch_.get(), arm_, &jac_scratch_, &jac);
    const int rows = with_rot ? 6 : 3;
    // Orientation rows are scaled so 1 rad weighs like rot_weight metres.
    Eigen::MatrixXd j = jac.topRows(rows);
    Eigen::VectorXd e = err.head(rows);
    if (with_rot) {
      j.bottomRows(3) *= options.rot_weight;
      e.tail(3) *= options.rot_weight;
    }
    const Eigen::MatrixXd jjt = j * j.transpose() + options.damping * options.damping * Eigen::MatrixXd::Identity(rows, rows);
    Vec7 dq = j.transpose() * jjt.ldlt().solve(e);
    const double norm = dq.cwiseAbs().maxCoeff();
    if (norm > options.max_step) dq *= options.max_step / norm;
    q = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
  }
}

IkResult IkSolver::Solve(const IkTarget& target, const Eigen::VectorXd& q_seed, const mjData* reference, Rng* rng,
                         const IkOptions& options) {
  if (q_seed.size() != panda::kArmDof) {
    throw std::invalid_argument(fmt::format("IK: seed has {} entries, expected 7", q_seed.size()));
  }
  if (!target.pos_w.allFinite() || (target.quat_w && !target.quat_w->coeffs().allFinite())) {
    throw std::invalid_argument("IK: target is not finite");
  }
  mju_copy(scratch_->qpos, reference->qpos, model_->nq);
  IkResult best;
  double best_score = std::numeric_limits<double>::infinity();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    Vec7 q0;
    if (attempt == 0) {
      q0 = Vec7(q_seed).cwiseMax(lower_).cwiseMin(upper_);
    } else {
      for (int i = 0; i < panda::kArmDof; ++i) q0[i] = lower_[i] + unit(*rng) * (upper_[i] - lower_[i]);
    }
    double pos_err = 0, rot_err = 0;
    const Vec7 q = Descend(target, q0, options, &pos_err, &rot_err, &best.iterations);
    best.attempts = attempt + 1;
    const bool converged = pos_err < options.pos_tolerance && rot_err < options.rot_tolerance;
    const double score = pos_err / options.pos_tolerance + rot_err / options.rot_tolerance;
    if (converged || score < best_score) {
      best_score = score;
      best.q = q;
      best.pos_error = pos_err;
      best.rot_error = rot_err;
    }
    if (converged) {
      best.status = IkStatus::kSuccess;
      return best;
    }
  }
  best.status = IkStatus::kNotConverged;
  return best;
}

}  // namespace envs

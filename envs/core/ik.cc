#include "envs/core/ik.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace envs {

const char* AsString(IkStatus status) {
  switch (status) {
    case IkStatus::kSuccess: return "success";
    case IkStatus::kPositionOnly: return "position_only";
    case IkStatus::kRejected: return "rejected";
    case IkStatus::kNotConverged: return "not_converged";
  }
  return "unknown";
}

IkSolver::IkSolver(const mjModel* model, const RobotInfo& robot)
    : model_(model), scratch_(mj_makeData(model)), qpos_adr_(robot.arm_qpos_adr), dof_adr_(robot.arm_dof_adr),
      site_(robot.ee_site_id), lower_(robot.arm_lower), upper_(robot.arm_upper) {
  const int n = static_cast<int>(qpos_adr_.size());
  if (n == 0 || static_cast<int>(dof_adr_.size()) != n || lower_.size() != n || upper_.size() != n || site_ < 0)
    throw std::invalid_argument(fmt::format("IK: robot '{}' needs arm joints with dof addresses and limits and an "
                                            "end-effector site (has {} joints, {} dofs, {} limits, site {})",
                                            robot.name, n, dof_adr_.size(), lower_.size(), site_));
  limited_ = lower_.allFinite() && upper_.allFinite();
  jac_.resize(6, n);
  jacp_.resize(3 * static_cast<size_t>(model->nv));
  jacr_.resize(3 * static_cast<size_t>(model->nv));
  q_.resize(n);
  dq_.resize(n);
  best_q_.resize(n);
}

void IkSolver::CheckOptions(const IkOptions& o) const {
  const bool ok = o.max_iterations >= 0 && o.restarts >= 0 && o.pos_tolerance > 0 && o.rot_tolerance > 0 &&
                  o.damping >= 0 && o.max_step > 0 && o.rot_weight >= 0 && o.restart_sigma >= 0;
  if (!ok)
    throw std::invalid_argument(fmt::format(
        "IK options: max_iterations {} and restarts {} must be >= 0, tolerances ({}, {}), max_step {} > 0, damping {}, "
        "rot_weight {} and restart_sigma {} >= 0", o.max_iterations, o.restarts, o.pos_tolerance, o.rot_tolerance,
        o.max_step, o.damping, o.rot_weight, o.restart_sigma));
  if (o.restart == IkRestart::kUniform && o.restarts > 0 && !limited_)
    throw std::invalid_argument("IK options: uniform restarts need limits on every arm joint (use kGaussian)");
}

void IkSolver::LoadReference(const mjData* reference) {
  mju_copy(scratch_->qpos, reference->qpos, model_->nq);
  mju_copy(scratch_->mocap_pos, reference->mocap_pos, 3 * model_->nmocap);
  mju_copy(scratch_->mocap_quat, reference->mocap_quat, 4 * model_->nmocap);
}

void IkSolver::SetArm(const Eigen::VectorXd& q) {
  for (size_t i = 0; i < qpos_adr_.size(); ++i) scratch_->qpos[qpos_adr_[i]] = q[i];
  mj_kinematics(model_, scratch_.get());
  mj_comPos(model_, scratch_.get());  // mj_jacSite needs subtree centres
}

void IkSolver::Clamp(Eigen::VectorXd* q) const { *q = q->cwiseMax(lower_).cwiseMin(upper_); }

Eigen::Isometry3d IkSolver::SitePose(const Eigen::VectorXd& q, const mjData* reference) {
  if (q.size() != static_cast<int>(qpos_adr_.size()))
    throw std::invalid_argument(fmt::format("IK: q has {} entries, the arm {}", q.size(), qpos_adr_.size()));
  LoadReference(reference);
  SetArm(q);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(scratch_->site_xmat + 9 * site_);
  t.translation() = Eigen::Map<const Eigen::Vector3d>(scratch_->site_xpos + 3 * site_);
  return t;
}

Eigen::Matrix<double, 6, 1> IkSolver::PoseError(const Eigen::Vector3d& pos_w, const Eigen::Matrix3d& goal_rot) const {
  const Eigen::Map<const Eigen::Vector3d> p(scratch_->site_xpos + 3 * site_);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(scratch_->site_xmat + 9 * site_);
  const Eigen::AngleAxisd aa(goal_rot * r.transpose());
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = pos_w - p;
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

void IkSolver::DrawStart(int k, const IkOptions& options, Rng* rng) {
  const int n = static_cast<int>(qpos_adr_.size());
  if (options.restart == IkRestart::kUniform) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < n; ++i) starts_(i, k) = lower_[i] + unit(*rng) * (upper_[i] - lower_[i]);
  } else {
    std::normal_distribution<double> noise(0.0, options.restart_sigma);
    for (int i = 0; i < n; ++i) starts_(i, k) = starts_(i, 0) + noise(*rng);
    starts_.col(k) = starts_.col(k).cwiseMax(lower_).cwiseMin(upper_);
  }
}

IkSolver::Attempt IkSolver::Descend(const Eigen::Vector3d& pos_w, const Eigen::Matrix3d& goal_rot, double rot_weight,
                                    const IkOptions& o, Eigen::VectorXd* q) {
  auto converged = [&](const Eigen::Matrix<double, 6, 1>& e) {
    return e.head<3>().norm() < o.pos_tolerance && (rot_weight == 0 || e.tail<3>().norm() < o.rot_tolerance);
  };
  Attempt a;
  const int nv = model_->nv;
  Eigen::Matrix<double, 6, 1> e;
  for (int it = 0; it < o.max_iterations; ++it) {
    SetArm(*q);
    e = PoseError(pos_w, goal_rot);
    if (converged(e)) break;
    ++a.iterations;
    e.tail<3>() *= rot_weight;
    mj_jacSite(model_, scratch_.get(), jacp_.data(), jacr_.data(), site_);
    for (int i = 0; i < jac_.cols(); ++i) {
      for (int k = 0; k < 3; ++k) {
        jac_(k, i) = jacp_[k * nv + dof_adr_[i]];
        jac_(3 + k, i) = rot_weight * jacr_[k * nv + dof_adr_[i]];
      }
    }
    const Eigen::Matrix<double, 6, 6> A =
        jac_ * jac_.transpose() + o.damping * o.damping * Eigen::Matrix<double, 6, 6>::Identity();
    dq_.noalias() = jac_.transpose() * A.ldlt().solve(e);
    const double inf = dq_.cwiseAbs().maxCoeff();
    if (inf > o.max_step) dq_ *= o.max_step / inf;
    *q += dq_;
    Clamp(q);
  }
  SetArm(*q);
  e = PoseError(pos_w, goal_rot);
  a.pos_error = e.head<3>().norm();
  a.rot_error = e.tail<3>().norm();
  return a;
}

IkResult IkSolver::Solve(const IkTarget& target, const Eigen::VectorXd& q_seed, const mjData* reference, Rng* rng,
                         const IkOptions& options, const IkAccept& accept) {
  const int n = static_cast<int>(qpos_adr_.size());
  if (q_seed.size() != n) throw std::invalid_argument(fmt::format("IK: seed has {} entries, the arm {}", q_seed.size(), n));
  if (!q_seed.allFinite()) throw std::invalid_argument("IK: seed is not finite");
  if (!target.pos_w.allFinite() || (target.quat_w && !target.quat_w->coeffs().allFinite()))
    throw std::invalid_argument("IK: target is not finite");
  CheckOptions(options);
  LoadReference(reference);
  const bool with_rot = target.quat_w.has_value();
  const Eigen::Matrix3d goal_rot = with_rot ? target.quat_w->normalized().toRotationMatrix() : Eigen::Matrix3d::Identity();
  if (starts_.cols() < options.restarts + 1) starts_.resize(n, options.restarts + 1);
  starts_.col(0) = q_seed.cwiseMax(lower_).cwiseMin(upper_);

  IkResult result;
  double best_score = std::numeric_limits<double>::infinity();
  bool any_converged = false;
  // The full target first; then (fallback) its position alone from the same starts.
  const int passes = with_rot && options.position_fallback ? 2 : 1;
  for (int pass = 0; pass < passes; ++pass) {
    const double rot_weight = with_rot && pass == 0 ? options.rot_weight : 0.0;
    for (int k = 0; k <= options.restarts; ++k) {
      if (pass == 0 && k > 0) DrawStart(k, options, rng);
      q_ = starts_.col(k);
      const Attempt a = Descend(target.pos_w, goal_rot, rot_weight, options, &q_);
      ++result.attempts;
      result.iterations += a.iterations;
      const double rot_error = with_rot ? a.rot_error : 0.0;
      const bool converged = a.pos_error < options.pos_tolerance && (rot_weight == 0 || rot_error < options.rot_tolerance);
      if (converged && (!accept || accept(q_))) {
        result.status = pass == 0 ? IkStatus::kSuccess : IkStatus::kPositionOnly;
        result.q = q_;
        result.pos_error = a.pos_error;
        result.rot_error = rot_error;
        return result;
      }
      any_converged = any_converged || converged;
      const double score = a.pos_error / options.pos_tolerance + rot_error / options.rot_tolerance;
      if (pass == 0 && score < best_score) {
        best_score = score;
        best_q_ = q_;
        result.pos_error = a.pos_error;
        result.rot_error = rot_error;
      }
    }
  }
  result.status = any_converged ? IkStatus::kRejected : IkStatus::kNotConverged;
  result.q = best_q_;
  return result;
}

}  // namespace envs

#include "methods/psl/seq_ik.h"

#include <Eigen/Dense>
#include <mujoco/mujoco.h>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

namespace methods::psl {
namespace {

struct ScratchData {
  mjData* d;
  ScratchData(const mjModel* m, const mjData* ref) : d(mj_makeData(m)) { mj_copyData(d, m, ref); }
  ~ScratchData() { mj_deleteData(d); }
};

// 6-D error (position, rotation vector) of the site at the current kinematics of d.
Eigen::Matrix<double, 6, 1> PoseError(const IkArm& arm, const mjData* d, const Eigen::Vector3d& pos_w,
                                      const Eigen::Quaterniond& quat_w) {
  const Eigen::Map<const Eigen::Vector3d> p(d->site_xpos + 3 * arm.site);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * arm.site);
  const Eigen::AngleAxisd aa(quat_w.toRotationMatrix() * R.transpose());
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = pos_w - p;
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

void SetArm(const IkArm& arm, const Eigen::VectorXd& q, mjData* d) {
  for (size_t i = 0; i < arm.qpos_adr.size(); ++i) d->qpos[arm.qpos_adr[i]] = q[i];
  mj_kinematics(arm.model, d);
  mj_comPos(arm.model, d);  // mj_jacSite needs subtree centres
}

Eigen::VectorXd Clamp(const IkArm& arm, Eigen::VectorXd q) {
  for (size_t i = 0; i < arm.qpos_adr.size(); ++i) {
    for (int j = 0; j < arm.model->njnt; ++j) {
      if (arm.model->jnt_qposadr[j] != arm.qpos_adr[i] || !arm.model->jnt_limited[j]) continue;
      q[i] = std::clamp(q[i], arm.model->jnt_range[2 * j], arm.model->jnt_range[2 * j + 1]);
    }
  }
  return q;
}

// One damped-least-squares descent from q0.
IkResult Descend(const IkArm& arm, mjData* d, const Eigen::Vector3d& pos_w, const Eigen::Quaterniond& quat_w,
                 Eigen::VectorXd q, const IkConfig& c, double rot_weight) {
  auto converged = [&](const Eigen::Matrix<double, 6, 1>& e) {
    return e.head<3>().norm() < c.tol_pos_m && (rot_weight == 0 || e.tail<3>().norm() < c.tol_rot_rad);
  };
  const int n = static_cast<int>(arm.qpos_adr.size());
  std::vector<mjtNum> jacp(3 * arm.model->nv), jacr(3 * arm.model->nv);
  Eigen::Matrix<double, 6, 1> e;
  for (int it = 0; it < c.max_iters; ++it) {
    SetArm(arm, q, d);
    e = PoseError(arm, d, pos_w, quat_w);
    if (converged(e)) break;
    e.tail<3>() *= rot_weight;
    mj_jacSite(arm.model, d, jacp.data(), jacr.data(), arm.site);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        J(k, i) = jacp[k * arm.model->nv + arm.dof_adr[i]];
        J(3 + k, i) = rot_weight * jacr[k * arm.model->nv + arm.dof_adr[i]];
      }
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + c.damping * c.damping * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
    const double inf = dq.cwiseAbs().maxCoeff();
    if (inf > c.max_step_rad) dq *= c.max_step_rad / inf;
    q = Clamp(arm, q + dq);
  }
  SetArm(arm, q, d);
  e = PoseError(arm, d, pos_w, quat_w);
  return {converged(e), q, e.head<3>().norm(), e.tail<3>().norm()};
}

}  // namespace

IkResult SolveIk(const IkArm& arm, const mjData* reference, const Eigen::Vector3d& pos_w, const Eigen::Quaterniond& quat_w,
                 const Eigen::VectorXd& q_seed, const IkConfig& config,
                 const std::function<bool(const Eigen::VectorXd&)>& accept) {
  if (q_seed.size() != static_cast<int>(arm.qpos_adr.size()) || arm.dof_adr.size() != arm.qpos_adr.size() || arm.site < 0)
    throw std::invalid_argument(fmt::format("SolveIk: seed has {} joints, arm has {} qpos / {} dof addresses, site {}",
                                            q_seed.size(), arm.qpos_adr.size(), arm.dof_adr.size(), arm.site));
  ScratchData scratch(arm.model, reference);
  std::mt19937_64 rng(12345);  // fixed: the same target always gives the same answer
  std::normal_distribution<double> noise(0.0, config.restart_sigma);
  IkResult best;
  best.pos_err_m = 1e9;
  // Full pose first; a pose out of reach then gets the position alone (the official PyBullet IK returns its best
  // effort without any convergence test).
  for (double rot_weight : {1.0, 0.0}) {
    rng.seed(12345);
    for (int attempt = 0; attempt <= config.restarts; ++attempt) {
      Eigen::VectorXd q0 = q_seed;
      if (attempt > 0)
        for (int i = 0; i < q0.size(); ++i) q0[i] += noise(rng);
      IkResult r = Descend(arm, scratch.d, pos_w, quat_w, Clamp(arm, q0), config, rot_weight);
      r.position_only = rot_weight == 0;
      if (r.ok && (!accept || accept(r.q))) return r;
      if (r.pos_err_m < best.pos_err_m) best = r;
    }
  }
  best.ok = false;
  return best;
}

}  // namespace methods::psl

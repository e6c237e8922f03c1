// Inverse kinematics for the arm's grip site: damped least squares on MuJoCo site Jacobians (mj_jacSite) on a
// scratch mjData, joint limits by clamping, several restarts from random seeds. Expected failure is a status,
// not an exception (STYLE.md rule 10). Thread-compatible: one IkSolver per thread (it owns its mjData).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "envs/core/arm_dynamics.h"
#include "envs/core/mujoco_util.h"
#include "envs/core/task.h"

namespace envs {

enum class IkStatus {
  kSuccess,          // within tolerance
  kNotConverged,     // best residual above tolerance after all restarts (likely unreachable)
};
const char* AsString(IkStatus status);

struct IkTarget {
  Eigen::Vector3d pos_w = Eigen::Vector3d::Zero();  // grip site position, world, m
  std::optional<Eigen::Quaterniond> quat_w;         // grip site orientation, world; none: position only
};

struct IkOptions {
  int max_iterations = 150;     // per attempt
  int restarts = 8;             // random seeds tried after the given seed
  double pos_tolerance = 1e-3;  // m
  double rot_tolerance = 1e-2;  // rad
  double damping = 0.05;        // DLS lambda
  double max_step = 0.3;        // rad, per-iteration joint step cap
  double rot_weight = 0.3;      // m per rad: orientation error scale relative to position
};

struct IkResult {
  IkStatus status = IkStatus::kNotConverged;
  Eigen::VectorXd q;          // 7 arm joints of the best attempt (within limits)
  double pos_error = 0;       // m, at q
  double rot_error = 0;       // rad, at q (0 when no orientation target)
  int attempts = 0;           // seeds tried
  int iterations = 0;         // total DLS iterations
  explicit operator bool() const { return status == IkStatus::kSuccess; }
};

class IkSolver {
 public:
  // `model` must outlive the solver. Joints other than the arm keep the values of `reference` in Solve.
  explicit IkSolver(const mjModel* model);
  // Solves from q_seed first, then from uniform random joint vectors drawn with rng.
  // Throws std::invalid_argument for a seed of wrong size or a non-finite target.
  IkResult Solve(const IkTarget& target, const Eigen::VectorXd& q_seed, const mjData* reference, Rng* rng,
                 const IkOptions& options = {});
  // Grip-site pose at arm joints q (others from `reference`): forward kinematics on the scratch data.
  Eigen::Isometry3d SitePose(const Eigen::VectorXd& q, const mjData* reference);

 private:
  // One DLS descent from q; returns the final q and fills the errors.
  Vec7 Descend(const IkTarget& target, Vec7 q, const IkOptions& options, double* pos_err, double* rot_err,
               int* iterations);
  void SetArm(const Vec7& q);

  const mjModel* model_;
  DataPtr scratch_;
  ArmIndex arm_;
  Vec7 lower_, upper_;
  std::vector<double> jac_scratch_;
};

}  // namespace envs

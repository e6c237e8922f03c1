// Inverse kinematics for Seq's target poses: damped least squares on MuJoCo's site Jacobian (mj_jacSite) over the
// arm joints, on a scratch mjData, clamped to the joint limits, from a seed and then from deterministic restarts
// around it. Like the official code (psl_official_code.md §3.3) it starts from the episode's reset configuration.
// Stand-in until envs-core's IK service lands (envs/core/ik.h); the interface is what Seq needs of either.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace methods::psl {

struct IkConfig {
  int max_iters = 150;        // iterations per attempt
  double tol_pos_m = 0.002;   // accepted position error, m
  double tol_rot_rad = 0.03;  // accepted orientation error, rad (ignored when orientation is not constrained)
  double damping = 0.05;      // lambda of (J J^T + lambda^2 I)
  double max_step_rad = 0.3;  // largest joint update per iteration (inf-norm), rad
  int restarts = 8;           // extra attempts from seeded perturbations of the seed
  double restart_sigma = 0.5; // rad, std of those perturbations
};

struct IkResult {
  bool ok = false;
  Eigen::VectorXd q;      // arm joints, rad (best attempt even when !ok)
  double pos_err_m = 0;   // position error of q
  double rot_err_rad = 0; // orientation error of q
  bool position_only = false;  // the full pose was out of reach: q meets the position, orientation best effort
};

// What the solver needs of the robot; model must outlive it.
struct IkArm {
  const mjModel* model = nullptr;
  std::vector<int> qpos_adr;  // arm joints
  std::vector<int> dof_adr;   // same joints' dof addresses
  int site = -1;              // the controlled site (grip site)
};

// Solves site pose = (pos_w, quat_w); when no restart reaches the full pose, solves for the position alone. `reference` (copied) provides every other joint. `accept` may reject a
// converged solution (e.g. in collision) so that the next restart is tried. Deterministic for equal inputs.
IkResult SolveIk(const IkArm& arm, const mjData* reference, const Eigen::Vector3d& pos_w, const Eigen::Quaterniond& quat_w,
                 const Eigen::VectorXd& q_seed, const IkConfig& config = {},
                 const std::function<bool(const Eigen::VectorXd&)>& accept = nullptr);

}  // namespace methods::psl

// Inverse kinematics for a robot's end-effector site, the one IK of the code base (public: methods include it
// beside envs/env.h). Damped least squares on MuJoCo's site Jacobian (mj_jacSite) over the arm joints
// (RobotInfo), on the solver's own scratch mjData, clamped to the joint limits, from the caller's seed and then
// from restarts drawn from the caller's Rng. A converged solution may be vetoed by an accept callback (a collision
// check: the next restart is tried); with position_fallback, a pose no restart reaches is solved for its position
// alone. Expected failure is a status, not an exception.
// Thread-compatible: one IkSolver per thread. Solve reuses the solver's buffers: it allocates its result (and
// its table of starts when a call asks for more restarts than any before).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <vector>

#include "envs/core/mujoco_util.h"
#include "envs/env.h"

namespace envs {

enum class IkStatus {
  kSuccess,       // full target (position and, when given, orientation) within tolerance, accepted
  kPositionOnly,  // no restart reached the full pose; q meets the position, orientation best effort (fallback)
  kRejected,      // some attempts converged, but the accept callback rejected every one
  kNotConverged,  // no attempt within tolerance (likely out of reach)
};
const char* AsString(IkStatus status);

struct IkTarget {
  Eigen::Vector3d pos_w = Eigen::Vector3d::Zero();  // end-effector site position, world, m
  std::optional<Eigen::Quaterniond> quat_w;         // its orientation, world; none: position only
};

// Where restarts start.
enum class IkRestart {
  kUniform,   // uniform over the joint limits (needs limited joints)
  kGaussian,  // the seed + N(0, restart_sigma) per joint, clamped to the limits
};

struct IkOptions {
  int max_iterations = 150;     // DLS iterations per attempt
  int restarts = 8;             // attempts after the one from the seed
  double pos_tolerance = 1e-3;  // accepted position error, m
  double rot_tolerance = 1e-2;  // accepted orientation error (angle), rad
  double damping = 0.05;        // lambda of (J J^T + lambda^2 I)
  double max_step = 0.3;        // largest joint update per iteration (inf-norm), rad (m for slides)
  double rot_weight = 0.3;      // m per rad: how the orientation rows of the error and Jacobian are scaled
  IkRestart restart = IkRestart::kUniform;
  double restart_sigma = 0.5;   // kGaussian's standard deviation, rad
  bool position_fallback = false;  // when no attempt reaches the full pose: the same starts for the position alone
};

struct IkResult {
  IkStatus status = IkStatus::kNotConverged;
  Eigen::VectorXd q;       // arm joints of the returned attempt (within limits); on failure the best full-pose one
  double pos_error = 0;    // m, at q
  double rot_error = 0;    // rad, at q (0 when the target has no orientation)
  int attempts = 0;        // descents run (a fallback's count too)
  int iterations = 0;      // DLS iterations, all attempts
  // kSuccess or kPositionOnly.
  explicit operator bool() const { return status == IkStatus::kSuccess || status == IkStatus::kPositionOnly; }
};

// May veto a converged solution q (arm joints): false tries the next restart.
using IkAccept = std::function<bool(const Eigen::VectorXd& q)>;

class IkSolver {
 public:
  // `model` must outlive the solver; `robot` names the arm joints, limits and site (Env::robot()).
  IkSolver(const mjModel* model, const RobotInfo& robot);
  explicit IkSolver(const Env& env) : IkSolver(env.model(), env.robot()) {}
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;

  // Solves from q_seed (clamped to the limits) first, then from options.restarts restarts drawn with rng. Every
  // joint that is not an arm joint, and every mocap body, keeps its value in `reference`. Throws
  // std::invalid_argument for a seed of the wrong size, a non-finite target or bad options (which it names).
  IkResult Solve(const IkTarget& target, const Eigen::VectorXd& q_seed, const mjData* reference, Rng* rng,
                 const IkOptions& options = {}, const IkAccept& accept = nullptr);
  // End-effector site pose at arm joints q (the rest from `reference`): forward kinematics on the scratch data.
  Eigen::Isometry3d SitePose(const Eigen::VectorXd& q, const mjData* reference);

 private:
  struct Attempt {
    double pos_error = 0, rot_error = 0;
    int iterations = 0;
  };
  void CheckOptions(const IkOptions& options) const;
  void LoadReference(const mjData* reference);
  void SetArm(const Eigen::VectorXd& q);
  void Clamp(Eigen::VectorXd* q) const;
  // Fills restart column k (k >= 1) of starts_ from the seed (column 0) and rng.
  void DrawStart(int k, const IkOptions& options, Rng* rng);
  // One DLS descent from q (in place); rot_weight 0 solves for the position alone.
  Attempt Descend(const Eigen::Vector3d& pos_w, const Eigen::Matrix3d& goal_rot, double rot_weight,
                  const IkOptions& options, Eigen::VectorXd* q);
  // Position and orientation (angle-axis vector) error of the site at the scratch data's kinematics.
  Eigen::Matrix<double, 6, 1> PoseError(const Eigen::Vector3d& pos_w, const Eigen::Matrix3d& goal_rot) const;

  const mjModel* model_;
  DataPtr scratch_;
  std::vector<int> qpos_adr_, dof_adr_;
  int site_ = -1;
  Eigen::VectorXd lower_, upper_;
  bool limited_ = true;                 // every arm joint has finite limits
  // Reused buffers (sized once): restart starts (dof x attempts), the Jacobian and the current attempt.
  Eigen::MatrixXd starts_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac_;
  std::vector<double> jacp_, jacr_;
  Eigen::VectorXd q_, dq_, best_q_;
};

}  // namespace envs

// Joint-space motion planning with OMPL (paper Sec. 3.4 and App. D.2; official code mp_env.py): AIT*
// (Strub & Gammell, ICRA 2020, doi:10.1109/ICRA40945.2020.9197338) or RRTConnect in a RealVectorStateSpace over
// the arm's joint limits, path-length objective, a wall-clock budget; the first exact solution ends the search.
// The path is then shortcut (og::PathSimplifier), re-verified densely and resampled. Expected failures are
// statuses, never exceptions.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "harness/api/param_table.h"
#include "methods/planning/collision_checker.h"

namespace planning {

// The OMPL planner a search runs. Its words, in the order seq.planner lists them (tamp.planner lists them the
// other way round: methods/tamp/tamp_config.h).
enum class Planner { kAitStar, kRrtConnect };
inline constexpr harness::EnumName<Planner> kPlannerNames[] = {{Planner::kAitStar, "aitstar"},
                                                               {Planner::kRrtConnect, "rrtconnect"}};

// Why a plan exists or not. kNoIk is produced by callers (no joint goal), the rest by PlanJointPath.
enum class PlanStatus { kSolved, kNoIk, kStartInvalid, kGoalInvalid, kTimeout };
std::string AsString(PlanStatus status);  // "solved", "no_ik", "start_invalid", "goal_invalid", "timeout"

struct JointLimits {
  Eigen::VectorXd lower;  // rad, one per joint
  Eigen::VectorXd upper;  // rad
};

struct JointPlannerConfig {
  Planner planner = Planner::kAitStar;
  double time_s = 1.0;              // wall-clock budget of the search, s
  double resolution_rad = 0.01;     // largest joint-space step (Euclidean, rad) between checked states on an edge
  double sweep_m = 0.008;           // with a checker that bounds its travel (CollisionChecker::SweepBound): largest
                                    // travel of any checked point between checked states on an edge, m (used
                                    // instead of resolution_rad; keep it below twice the checker's margin)
  double simplify_time_s = 0.05;    // budget of the shortcutting pass, s (0: none)
  double max_step_rad = 0.05;       // largest joint step between returned waypoints (Euclidean, rad)
  uint64_t seed = 0;                // OMPL's global seed; applied only if OMPL has not drawn a number yet
};

struct JointPath {
  PlanStatus status = PlanStatus::kTimeout;
  std::vector<Eigen::VectorXd> waypoints;  // start ... goal when solved; empty otherwise
  double plan_time_s = 0;                  // search + simplification wall time, s
  double length_rad = 0;                   // Euclidean joint-space length of the returned path, rad
};

// Plans from start to goal (both inside limits). Throws std::invalid_argument for size mismatches or a
// non-positive budget.
JointPath PlanJointPath(const CollisionChecker& checker, const JointLimits& limits, const Eigen::VectorXd& start,
                        const Eigen::VectorXd& goal, const JointPlannerConfig& config);

// A start in contact (fingers still around an object after a stage, a hand next to what it released) is left
// through a joint-space ball of this radius around it that counts as free, rad (Euclidean). The official PSL code
// treats its start state as valid whatever it touches; seq and tamp both plan this way.
constexpr double kStartEscapeRad = 0.2;

// PlanJointPath from a start that may be in contact: when `checker` rejects the start, every state within
// kStartEscapeRad of it counts as valid too (the checker's SweepBound still spaces the edge checks).
// *start_escaped (optional) tells whether the start was in contact.
JointPath PlanJointPathFromContact(const CollisionChecker& checker, const JointLimits& limits,
                                   const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                   const JointPlannerConfig& config, bool* start_escaped = nullptr);

// True when every state on the straight segment a -> b, at steps of at most resolution_rad, is valid.
bool SegmentIsValid(const CollisionChecker& checker, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                    double resolution_rad);
// Steps PlanJointPath checks the edge a -> b in: by the checker's travel bound when it gives one (at most sweep_m
// of travel per step), else by joint angle (at most resolution_rad per step). At least 1.
int EdgeSteps(const CollisionChecker& checker, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
              const JointPlannerConfig& config);

// Inserts states so that consecutive waypoints are at most max_step_rad apart (Euclidean).
std::vector<Eigen::VectorXd> Densify(const std::vector<Eigen::VectorXd>& path, double max_step_rad);

}  // namespace planning

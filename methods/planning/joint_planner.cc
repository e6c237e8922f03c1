#include "methods/planning/joint_planner.h"

#include <chrono>
#include <cmath>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <stdexcept>

#include <fmt/format.h>

namespace planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Eigen::VectorXd ToEigen(const ob::State* state, int n) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = s->values[i];
  return q;
}

void CheckInputs(const JointLimits& limits, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                 const JointPlannerConfig& config) {
  const int n = static_cast<int>(limits.lower.size());
  if (n == 0 || limits.upper.size() != n || start.size() != n || goal.size() != n)
    throw std::invalid_argument(fmt::format("planning::PlanJointPath: sizes differ (lower {}, upper {}, start {}, goal {})",
                                            n, limits.upper.size(), start.size(), goal.size()));
  if (!(config.time_s > 0) || !(config.resolution_rad > 0) || !(config.max_step_rad > 0) || !(config.sweep_m > 0))
    throw std::invalid_argument("planning::PlanJointPath: time_s, resolution_rad, sweep_m and max_step_rad must be > 0");
}

// A joint space whose edges are cut by the checker's travel bound: OMPL asks validSegmentCount for every edge
// it checks (the planners' motion checks and the path simplifier), so no checked point travels more than
// sweep_m between two checked states.
class SweepSpace final : public ob::RealVectorStateSpace {
 public:
  SweepSpace(int n, const CollisionChecker& checker, const JointPlannerConfig& config)
      : ob::RealVectorStateSpace(n), checker_(checker), config_(config) {}
  unsigned int validSegmentCount(const ob::State* a, const ob::State* b) const override {
    const int n = static_cast<int>(getDimension());
    return static_cast<unsigned int>(EdgeSteps(checker_, ToEigen(a, n), ToEigen(b, n), config_));
  }

 private:
  const CollisionChecker& checker_;
  JointPlannerConfig config_;
};

bool BoundsTravel(const CollisionChecker& checker, int n) { return checker.SweepBound(Eigen::VectorXd::Ones(n)) > 0; }

ob::SpaceInformationPtr MakeSpace(const CollisionChecker& checker, const JointLimits& limits,
                                  const JointPlannerConfig& config) {
  const int n = static_cast<int>(limits.lower.size());
  const double resolution_rad = config.resolution_rad;
  auto space = BoundsTravel(checker, n) ? std::make_shared<SweepSpace>(n, checker, config)
                                        : std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int i = 0; i < n; ++i) {
    bounds.setLow(i, limits.lower[i]);
    bounds.setHigh(i, limits.upper[i]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&checker, n, si_raw = si.get()](const ob::State* s) {
    return si_raw->satisfiesBounds(s) && checker.IsValid(ToEigen(s, n));
  });
  // OMPL's resolution is a fraction of the space's extent.
  si->setStateValidityCheckingResolution(resolution_rad / space->getMaximumExtent());
  si->setup();
  return si;
}

ob::PlannerPtr MakePlanner(const ob::SpaceInformationPtr& si, Planner planner) {
  switch (planner) {
    case Planner::kRrtConnect: return std::make_shared<og::RRTConnect>(si);
    case Planner::kAitStar: return std::make_shared<og::AITstar>(si);
  }
  throw std::logic_error("planning::PlanJointPath: planning::Planner value without a case");
}

double PathLength(const std::vector<Eigen::VectorXd>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

void SeedOnce(uint64_t seed) {
  static bool seeded = false;
  if (seeded) return;
  seeded = true;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed % 4294967291ULL) + 1);
}

}  // namespace

std::string AsString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kNoIk: return "no_ik";
    case PlanStatus::kStartInvalid: return "start_invalid";
    case PlanStatus::kGoalInvalid: return "goal_invalid";
    case PlanStatus::kTimeout: return "timeout";
  }
  return "unknown";
}

int EdgeSteps(const CollisionChecker& checker, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
              const JointPlannerConfig& config) {
  const double travel = checker.SweepBound(b - a);
  const double steps = travel > 0 ? travel / config.sweep_m : (b - a).norm() / config.resolution_rad;
  return std::max(1, static_cast<int>(std::ceil(steps)));
}

bool SegmentIsValid(const CollisionChecker& checker, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                    double resolution_rad) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution_rad)));
  for (int i = 0; i <= steps; ++i)
    if (!checker.IsValid(a + (b - a) * (static_cast<double>(i) / steps))) return false;
  return true;
}

std::vector<Eigen::VectorXd> Densify(const std::vector<Eigen::VectorXd>& path, double max_step_rad) {
  if (path.empty()) return {};
  std::vector<Eigen::VectorXd> out{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const int steps = std::max(1, static_cast<int>(std::ceil((path[i] - path[i - 1]).norm() / max_step_rad)));
    for (int k = 1; k <= steps; ++k) out.push_back(path[i - 1] + (path[i] - path[i - 1]) * (static_cast<double>(k) / steps));
  }
  return out;
}

JointPath PlanJointPath(const CollisionChecker& checker, const JointLimits& limits, const Eigen::VectorXd& start,
                        const Eigen::VectorXd& goal, const JointPlannerConfig& config) {
  CheckInputs(limits, start, goal, config);
  SeedOnce(config.seed);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  JointPath result;
  const int n = static_cast<int>(start.size());
  // Endpoint checks first: OMPL would report them too, but less specifically.
  const ob::SpaceInformationPtr si = MakeSpace(checker, limits, config);
  ob::ScopedState<ob::RealVectorStateSpace> s(si->getStateSpace()), g(si->getStateSpace());
  for (int i = 0; i < n; ++i) s[i] = start[i], g[i] = goal[i];
  if (!si->isValid(s.get())) return {PlanStatus::kStartInvalid, {}, elapsed(), 0};
  if (!si->isValid(g.get())) return {PlanStatus::kGoalInvalid, {}, elapsed(), 0};
  // Search until the first exact solution or the budget.
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  ob::PlannerPtr planner = MakePlanner(si, config.planner);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(config.time_s), ob::exactSolnPlannerTerminationCondition(pdef)));
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution())
    return {PlanStatus::kTimeout, {}, elapsed(), 0};
  // Shortcut, then keep the path only if every edge passes a dense check at the planner's resolution.
  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  if (config.simplify_time_s > 0) og::PathSimplifier(si).simplify(path, config.simplify_time_s);
  std::vector<Eigen::VectorXd> waypoints;
  for (size_t i = 0; i < path.getStateCount(); ++i) waypoints.push_back(ToEigen(path.getState(i), n));
  const bool by_travel = BoundsTravel(checker, n);
  for (size_t i = 1; i < waypoints.size(); ++i) {
    const Eigen::VectorXd &a = waypoints[i - 1], &b = waypoints[i];
    // Same spacing as the search's (a step of exactly |b - a| / steps checks each edge at that many states).
    const double step = by_travel ? (b - a).norm() / EdgeSteps(checker, a, b, config) + 1e-12 : config.resolution_rad;
    if (!SegmentIsValid(checker, a, b, step)) return {PlanStatus::kTimeout, {}, elapsed(), 0};
  }
  waypoints.front() = start;
  waypoints.back() = goal;
  result.status = PlanStatus::kSolved;
  result.waypoints = Densify(waypoints, config.max_step_rad);
  result.length_rad = PathLength(result.waypoints);
  result.plan_time_s = elapsed();
  return result;
}

JointPath PlanJointPathFromContact(const CollisionChecker& checker, const JointLimits& limits,
                                   const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                   const JointPlannerConfig& config, bool* start_escaped) {
  const bool start_free = checker.IsValid(start);
  if (start_escaped) *start_escaped = !start_free;
  if (start_free) return PlanJointPath(checker, limits, start, goal, config);
  const FunctionChecker escape(
      [&](const Eigen::VectorXd& q) { return checker.IsValid(q) || (q - start).norm() < kStartEscapeRad; }, &checker);
  return PlanJointPath(escape, limits, start, goal, config);
}

}  // namespace planning

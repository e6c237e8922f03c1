// The collision-checking plug-in point of the planners (like OMPL's StateValidityChecker): one pure
// virtual IsValid(q). Thread-safety contract: implementations here keep a scratch mjData, so one instance must be
// used from one thread at a time (OMPL's AIT* and RRTConnect call it from the planning thread only).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <utility>

namespace planning {

class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;
  // True when arm configuration q (rad, one entry per planned joint) is collision-free.
  virtual bool IsValid(const Eigen::VectorXd& q) const = 0;
  // An upper bound (m) on how far any checked point of the robot (and of a carried object) travels along the
  // straight joint-space motion q -> q + dq, from any q; 0 when the checker gives none. With a bound, the planner
  // spaces the states it checks on an edge by travel (JointPlannerConfig::sweep_m) instead of by joint angle, so
  // that a checker's margin covers what happens between two checked states.
  virtual double SweepBound(const Eigen::VectorXd& dq) const { return 0; }
};

// Every configuration is valid (tests, and planning in free space).
class AllValidChecker final : public CollisionChecker {
 public:
  bool IsValid(const Eigen::VectorXd&) const override { return true; }
};

// Wraps a callable, so tests and callers can pass a lambda wherever a checker is accepted. `sweep_from`
// (optional, must outlive this) lends its SweepBound, for a lambda that wraps that checker.
class FunctionChecker final : public CollisionChecker {
 public:
  explicit FunctionChecker(std::function<bool(const Eigen::VectorXd&)> fn, const CollisionChecker* sweep_from = nullptr)
      : fn_(std::move(fn)), sweep_from_(sweep_from) {}
  bool IsValid(const Eigen::VectorXd& q) const override { return fn_(q); }
  double SweepBound(const Eigen::VectorXd& dq) const override { return sweep_from_ ? sweep_from_->SweepBound(dq) : 0; }

 private:
  std::function<bool(const Eigen::VectorXd&)> fn_;
  const CollisionChecker* sweep_from_;
};

}  // namespace planning

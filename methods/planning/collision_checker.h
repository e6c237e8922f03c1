// The collision-checking plug-in point of the planners (STYLE.md rule 8, OMPL's StateValidityChecker): one pure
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
};

// Every configuration is valid (tests, and planning in free space).
class AllValidChecker final : public CollisionChecker {
 public:
  bool IsValid(const Eigen::VectorXd&) const override { return true; }
};

// Wraps a callable, so tests and callers can pass a lambda wherever a checker is accepted.
class FunctionChecker final : public CollisionChecker {
 public:
  explicit FunctionChecker(std::function<bool(const Eigen::VectorXd&)> fn) : fn_(std::move(fn)) {}
  bool IsValid(const Eigen::VectorXd& q) const override { return fn_(q); }

 private:
  std::function<bool(const Eigen::VectorXd&)> fn_;
};

}  // namespace planning

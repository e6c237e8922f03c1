// tamp's refinement: depth-first over an operator skeleton, binding each pick to a grasp sample and each place to
// a placement sample, with the key poses, straight segments and motion plans that make them executable; a failing
// step backtracks into the previous step's next sample. Records why samples were rejected.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "methods/tamp/domain.h"
#include "methods/tamp/planner.h"
#include "methods/tamp/scene.h"
#include "methods/tamp/segments.h"

namespace methods::tamp {

// A world state between two skeleton steps.
struct Node {
  Qpos qpos;                        // world state: arm joints, object poses
  Eigen::VectorXd q;                // arm joints, rad
  int held = -1;                    // TaskInfo object held, or -1
  Grasp grasp;                      // how `held` is held
  Qpos grasp_qpos;                  // the world at the grasp (arm at the grasp joints): fixes hand-to-object
};

// The checkers one skeleton step uses for all its samples: `move` for its key poses and motion plans, `near`
// (a smaller margin) for the straight segments that work next to surfaces.
struct StepCheckers {
  std::unique_ptr<planning::SimChecker> move;
  std::unique_ptr<planning::SimChecker> near;
};

class Refiner {
 public:
  // Every argument must outlive the refiner; one refiner per Plan() call (it counts that call's failures).
  Refiner(const TampScene& scene, SegmentBuilder* segments, const TampConfig& config, envs::Rng* rng,
          std::chrono::steady_clock::time_point deadline);

  // Refines skeleton[k..] from `node`, appending the executable segments; true when every step is bound.
  bool Refine(const std::vector<Action>& skeleton, size_t k, const Node& node, std::vector<Segment>* segments);

  // The failure kind of the deepest skeleton step that failed (kNone while nothing failed).
  PlanFailure deepest_failure() const { return deepest_failure_; }
  int samples_tried() const { return samples_tried_; }
  // Samples rejected, by where ("pick.pregrasp_ik", "place.carry_mp", ...).
  const std::map<std::string, int>& rejects() const { return rejects_; }

 private:
  bool RefinePick(const std::vector<Action>& skeleton, size_t k, const Node& node, std::vector<Segment>* segments);
  bool RefinePlace(const std::vector<Action>& skeleton, size_t k, const Node& node, std::vector<Segment>* segments);
  // Grasp g of object o from node: the segments transit, approach, close, lift and the node after the lift.
  // False (with the failure recorded) when a key pose, segment or motion plan is not found.
  bool PickSegments(int k, const Node& node, int o, const Grasp& g, const StepCheckers& checkers,
                    std::vector<Segment>* out, Node* child);
  // Placement p of the held object o in region r: the segments carry, lower, open, retreat and the node after.
  bool PlaceSegments(int k, const Node& node, int o, int r, const Placement& p, const StepCheckers& checkers,
                     std::vector<Segment>* out, Node* child);
  int ObjectIndex(const std::string& name) const;
  int RegionIndex(const std::string& name) const;
  void Fail(int k, PlanFailure f, const char* where);
  bool OutOfTime() const { return std::chrono::steady_clock::now() >= deadline_; }

  const TampScene& scene_;
  SegmentBuilder* segments_;
  const TampConfig& config_;
  envs::Rng* rng_;
  std::chrono::steady_clock::time_point deadline_;
  int deepest_ = -1;                            // deepest skeleton step that failed
  PlanFailure deepest_failure_ = PlanFailure::kNone;
  int samples_tried_ = 0;
  std::map<std::string, int> rejects_;
};

}  // namespace methods::tamp

// The arm motions tamp's refinement strings together, each checked on the scene: IK for a key pose (pre-grasp,
// pre-place) whose solution passes a checker, straight grip-site lines as joint waypoints (approach, lift, lower,
// retreat), and OMPL joint-space motion plans between key poses (transit, carry).
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <vector>

#include "envs/core/ik.h"
#include "methods/planning/collision_checker.h"
#include "methods/tamp/planner.h"
#include "methods/tamp/scene.h"

namespace methods::tamp {

// One straight grip-site line: from `from` to `to` at a fixed orientation, and which of its points are checked.
struct Line {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();  // grip-site start, world, m (the path's first waypoint reaches it)
  Eigen::Vector3d to = Eigen::Vector3d::Zero();    // grip-site end, world, m
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();  // grip-site orientation along the line, world
  double skip_m = 0;        // points closer than this to `from` are not collision-checked, m
  double skip_end_m = 0;    // points closer than this to `to` are not collision-checked, m (fingertips meet the
                            // table or bin floor at a low grasp, as a real grasp does)
  double stop_after_m = -1; // >= 0: a line blocked by a collision after at least this distance ends there
                            // (lowering onto a peg until the hand would touch it), m
};

class SegmentBuilder {
 public:
  // scene and rng must outlive the builder; rng is the planner's (restarts and IK draw from it in call order).
  SegmentBuilder(const TampScene& scene, const TampConfig& config, uint64_t seed, envs::Rng* rng);

  // IK for grip-site pose (pos, rot) at world state qpos whose solution passes `checker`, seeded with seed_q
  // and then with uniform draws inside the joint limits. False when no try succeeds or the pose is out of reach.
  bool SolvePose(const Eigen::Vector3d& pos, const Eigen::Matrix3d& rot, const Eigen::VectorXd& seed_q,
                 const planning::CollisionChecker& checker, const Qpos& qpos, Eigen::VectorXd* out);
  // `line` as joint waypoints starting at q0 (which must reach line.from), one IK point per kLineStepM seeded
  // from the previous one. *reached (optional) gets the last grip-site point on the path.
  bool StraightPath(const Eigen::VectorXd& q0, const Line& line, const planning::CollisionChecker& checker,
                    const Qpos& qpos, std::vector<Eigen::VectorXd>* path, Eigen::Vector3d* reached = nullptr);
  // An OMPL motion plan start -> goal (a start in contact leaves through planning's escape ball), with
  // tamp.motion_time_s or what is left until `deadline`, whichever is less.
  bool Motion(const planning::CollisionChecker& checker, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
              std::chrono::steady_clock::time_point deadline, std::vector<Eigen::VectorXd>* path);

 private:
  const TampScene& scene_;
  TampConfig config_;
  uint64_t seed_;
  envs::Rng* rng_;
  envs::IkSolver ik_;
};

}  // namespace methods::tamp

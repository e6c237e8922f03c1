// Collision checking with MuJoCo's own collision model on a scratch mjData (privileged; like the validity check
// of the official PSL code, which asks the simulator for contacts: methods/planning/README.md): set the arm to q (a held object follows the hand), run
// mj_kinematics + mj_collision, and count the contacts that matter: robot-robot, robot-scene, held-object-scene.
// Robot-held-object contacts are ignored. Contacts between scene objects (a can on a bin floor) never count.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "methods/planning/collision_checker.h"
#include "methods/planning/robot_spheres.h"

namespace planning {

// The margin seq and tamp give the robot's and a held object's geoms when they plan arm motions, m.
constexpr double kMotionMarginM = 0.005;

struct SimCheckerConfig {
  double margin_m = 0.0;  // a contact counts when its distance is below this, m (0: penetration only); robot and
                          // held-object geoms get this margin in a private model copy so MuJoCo reports them
  int held_body = -1;     // body of a grasped free object carried with the hand, or -1
  std::vector<int> ignored_bodies;  // contacts touching these bodies never count (e.g. the object about to be grasped)
};

// Not thread-safe (scratch mjData); see collision_checker.h.
class SimChecker final : public CollisionChecker {
 public:
  // robot (and its model) must outlive the checker. `reference` (copied) gives every non-arm joint: fingers,
  // object poses; with held_body set, the object's pose relative to the hand is taken from it.
  SimChecker(const RobotSpheres& robot, const mjData* reference, SimCheckerConfig config = {});
  ~SimChecker() override;
  SimChecker(const SimChecker&) = delete;
  SimChecker& operator=(const SimChecker&) = delete;

  bool IsValid(const Eigen::VectorXd& q) const override;
  // Number of counted contacts at q (0 means valid).
  int CountCollisions(const Eigen::VectorXd& q) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planning

// The geometric half of `tamp`, its API: TampPlanner::Plan searches the symbolic layer's skeletons (domain.h) and
// refines each in turn (refine.h: samplers.h for grasps and placements, segments.h for IK, straight approach /
// lift / lower / retreat segments and OMPL motion plans with the `sim` collision checker, the held object
// attached while moving it). methods/tamp/README.md. Works on a scratch copy of the privileged simulator state
// (scene.h); never steps the env.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"
#include "methods/tamp/domain.h"
#include "methods/tamp/tamp_config.h"

namespace methods::tamp {

// Why a refinement failed (the deepest skeleton step's last failure).
enum class PlanFailure { kNone, kNoPlan, kIk, kMotionPlan, kBudget };
const char* AsString(PlanFailure f);  // "none", "no_plan", "ik", "motion_plan", "budget"

// A grasp: the grip-site pose at the grasp and the object's pose then (so the hand-to-object transform is fixed).
struct Grasp {
  Eigen::Vector3d hand_pos = Eigen::Vector3d::Zero();
  Eigen::Matrix3d hand_rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d obj_pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond obj_quat = Eigen::Quaterniond::Identity();
  double hover_m = 0.06;             // pre-grasp height above the grasp, m
  double finger_half = 0.04;         // half the object's width between the fingers (finger opening when held), m
};
// A placement: where the object's origin goes at release, and the grip-site pose that puts it there.
struct Placement {
  Eigen::Vector3d obj_pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond obj_quat = Eigen::Quaterniond::Identity();
  Eigen::Vector3d hand_pos = Eigen::Vector3d::Zero();
  Eigen::Matrix3d hand_rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rest_pos = Eigen::Vector3d::Zero();  // where the origin comes to rest after the release (on the
                                                       // bin floor / the table around the peg), m
  double raise_m = 0.1;              // pre-place height above the release pose (object clears walls/pegs), m
};

// One piece of the executable plan.
struct Segment {
  enum class Kind { kPath, kGripper };
  enum class Check { kNone, kGrasped, kHeld, kPlaced };
  Kind kind = Kind::kPath;
  std::vector<Eigen::VectorXd> path;  // kPath: joint waypoints (first = start)
  double gripper = -1;                // -1 open, +1 closed, during the segment
  int steps = 0;                      // kGripper: env steps (kGrasped: at most, ends once grasped)
  int settle_steps = 0;               // kPath: at most this many extra steps at the last waypoint, until the grip
                                      // site is within 3 mm of settle_site
  Eigen::Vector3d settle_site = Eigen::Vector3d::Zero();  // grip-site position at the last waypoint, world, m
  Check check = Check::kNone;         // what must hold after the segment
  int object = -1, region = -1;       // TaskInfo indices the check refers to (kHeld with a region: held, or
                                      // already inside that region, e.g. slipped out at the end of lowering)
  std::string label;                  // e.g. "transit", "approach", "close", "lift", "carry", "lower", "open", "retreat"
};

struct TampPlan {
  std::vector<Action> skeleton;
  std::vector<Segment> segments;
  PlanFailure failure = PlanFailure::kNone;
  int skeletons = 0;                  // skeletons found by the symbolic search
  int samples_tried = 0;              // grasp + placement samples evaluated
  std::map<std::string, int> rejects; // samples rejected, by where: "pick.pregrasp_ik", "place.carry_mp", ...
};

// Plans from the env's current privileged state (arm joints, object poses) for env's task until `deadline`.
// Build it right after Env::Reset: the grip-site orientation then is the top-down orientation grasps turn
// about world z (and the wrist range is counted from it). Plan() may be called again later (re-planning).
class TampPlanner {
 public:
  TampPlanner(const envs::Env& env, TampConfig config, uint64_t seed);
  ~TampPlanner();
  TampPlan Plan(std::chrono::steady_clock::time_point deadline);
  // Samplers (public for tests). n samples at most, best first.
  std::vector<Grasp> SampleGrasps(const mjData* world, int object, int n);
  std::vector<Placement> SamplePlacements(const Grasp& grasp, int object, int region, int n);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace methods::tamp

// The Sequencing Module's parameters (seq.*): one struct, described once by SeqParamTable(), which gives both the
// ParamSpecs psl and saycan register and the reading of a cell's ParamSet (harness/README.md, "Declaring
// parameters"). Modes are enums, parsed once when the config is read.
#pragma once

#include "harness/api/param_table.h"
#include "methods/planning/joint_planner.h"

namespace methods::seq {

// Where target positions come from: sim state, or two RGB-D views + segmentation (App. D.2).
enum class PoseSource { kOracle, kVision };
inline constexpr harness::EnumName<PoseSource> kPoseSourceNames[] = {{PoseSource::kOracle, "oracle"},
                                                                     {PoseSource::kVision, "vision"}};

// The planner's collision model: robot spheres against the scene cloud, or MuJoCo's collision (privileged).
enum class Collision { kPointcloud, kSim };
inline constexpr harness::EnumName<Collision> kCollisionNames[] = {{Collision::kPointcloud, "pointcloud"},
                                                                   {Collision::kSim, "sim"}};

// How a path is followed: joints set along it (the official code), or the joint controller in simulation.
enum class Exec { kTeleport, kTrack };
inline constexpr harness::EnumName<Exec> kExecNames[] = {{Exec::kTeleport, "teleport"}, {Exec::kTrack, "track"}};

// Where a place pre-pose puts the hand: the approach rule's fixed offset from the region, which assumes the
// scripted grasp (the official code), or that offset's xy replaced by where the held object sits in the hand, so
// the object's origin comes over the region's target whatever the grasp (methods/seq/README.md, "Place targets").
enum class PlaceTarget { kFixed, kHeld };
inline constexpr harness::EnumName<PlaceTarget> kPlaceTargetNames[] = {{PlaceTarget::kFixed, "fixed"},
                                                                      {PlaceTarget::kHeld, "held"}};

struct SeqConfig {
  PoseSource pose = PoseSource::kOracle;
  double pose_noise_sigma = 0.0;   // N(0, sigma) added per axis to target positions, m
  planning::Planner planner = planning::Planner::kAitStar;  // words in planning::kPlannerNames' order
  double plan_time = 1.0;          // planner budget per stage transition, s
  Collision collision = Collision::kPointcloud;
  Exec exec = Exec::kTeleport;
  int stage_timeout = 25;          // H_l: env steps per stage before it times out
  bool motion_plan = true;         // false: jump straight to the IK goal (the official default)
  PlaceTarget place = PlaceTarget::kFixed;
  double place_dz = 0.0;           // added to a place pre-pose's height, m (0: the rule's)

  bool operator==(const SeqConfig&) const = default;
};

// The one declaration of every seq.* key.
const harness::ParamTable<SeqConfig>& SeqParamTable();

}  // namespace methods::seq

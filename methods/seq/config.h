// The Sequencing Module's parameters (seq.*), declared for grids, and the resolved config struct.
#pragma once

#include <string>
#include <vector>

#include "harness/api/params.h"

namespace methods::psl {

// Every seq.* key with default, range and doc (psl-harness params lists them).
std::vector<harness::ParamSpec> SeqParams();

// The resolved seq.* values of a cell.
struct SeqConfig {
  std::string pose = "oracle";        // seq.pose: oracle (sim state) | vision (RGB-D + segmentation, App. D.2)
  double pose_noise_sigma = 0.0;      // seq.pose_noise_sigma: N(0, sigma) added per axis to target positions, m
  std::string planner = "aitstar";    // seq.planner: aitstar | rrtconnect
  double plan_time = 1.0;             // seq.plan_time: planner budget per stage transition, s
  std::string collision = "pointcloud";  // seq.collision: pointcloud | sim
  std::string exec = "teleport";      // seq.exec: teleport (set joints along the path) | track (joint controller)
  int stage_timeout = 25;             // seq.stage_timeout: H_l, env steps per stage before it times out
  bool use_planner = true;            // seq.motion_plan: false = jump straight to the IK goal (official default)
};

// Reads every seq.* key; throws std::logic_error naming a missing or mistyped key.
SeqConfig SeqConfigFromParams(const harness::ParamSet& params);

}  // namespace methods::psl

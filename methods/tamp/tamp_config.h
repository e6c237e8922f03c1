// The declared `tamp.*` parameters (README.md in this folder): one struct, described once by TampParamTable(),
// which gives both the ParamSpecs `tamp` registers and the reading of a cell's ParamSet. The planner reads
// samples, plan_budget_s, motion_time_s, planner and skeletons; the episode the rest.
#pragma once

#include "harness/api/param_table.h"
#include "methods/planning/joint_planner.h"

namespace methods::tamp {

// tamp.planner lists rrtconnect first (its default); seq.planner lists the same words the other way round.
inline constexpr harness::EnumName<planning::Planner> kTampPlannerNames[] = {
    {planning::Planner::kRrtConnect, "rrtconnect"}, {planning::Planner::kAitStar, "aitstar"}};

struct TampConfig {
  int samples = 8;               // samples drawn per sampler call (grasps of a pick, placements of a place)
  double plan_budget_s = 20;     // planning wall clock per episode, all (re)plans together, s
  double motion_time_s = 1.0;    // OMPL budget per motion plan, s
  planning::Planner planner = planning::Planner::kRrtConnect;  // OMPL motion planner
  int skeletons = 4;             // operator skeletons (of the shortest length) tried in turn
  double horizon_scale = 1.0;    // episode length = ceil(task horizon x this) env steps
  double track_step_rad = 0.12;  // largest joint change (inf-norm) between tracked waypoints, rad per env step
  int max_replans = 3;           // re-plans after an outcome differs from the plan

  bool operator==(const TampConfig&) const = default;
};

// The one declaration of every tamp.* key.
const harness::ParamTable<TampConfig>& TampParamTable();

}  // namespace methods::tamp

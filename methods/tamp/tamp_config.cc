#include "methods/tamp/tamp_config.h"

namespace methods::tamp {

const harness::ParamTable<TampConfig>& TampParamTable() {
  using C = TampConfig;
  static const auto table =
      harness::ParamTable<C>("tamp.")
          .Int(PSL_FIELD(C, samples), 1, 100, "samples per sampler call (grasps of a pick, placements of a place)")
          .Float(PSL_FIELD(C, plan_budget_s), 0.01, 600.0, "planning wall clock per episode, all (re)plans together, s")
          .Float(PSL_FIELD(C, motion_time_s), 0.01, 60.0, "OMPL budget per motion plan, s")
          .Enum(PSL_FIELD(C, planner), kTampPlannerNames, "OMPL motion planner")
          .Int(PSL_FIELD(C, skeletons), 1, 64, "operator skeletons of the shortest length tried in turn")
          .Float(PSL_FIELD(C, horizon_scale), 1.0, 40.0, "episode length = task horizon x this (1 = PSL's horizon)")
          .Float(PSL_FIELD(C, track_step_rad), 0.02, 0.5,
                 "largest joint change between tracked waypoints (inf-norm), rad per env step")
          .Int(PSL_FIELD(C, max_replans), 0, 20, "re-plans after an outcome differs from the plan's effect");
  return table;
}

}  // namespace methods::tamp

#include "methods/raps/raps_config.h"

namespace methods::raps {

const harness::ParamTable<RapsConfig>& RapsParamTable() {
  using C = RapsConfig;
  static const auto table =
      harness::ParamTable<C>("raps.")
          .Enum(PSL_FIELD(C, learner), kLearnerNames,
                "learner over the flat [scores | args] action (the paper's RAPS: DreamerV2, not built)")
          .Enum(PSL_FIELD(C, obs), kRapsObsNames,
                "global view: every object's world pose + proprioception, or the agentview camera")
          .Int(PSL_FIELD(C, horizon), 0, 1000,
               "primitives per episode; 0 = 5 for a one-stage task, 15 for a multi-stage one")
          .Float(PSL_FIELD(C, action_scale), 0.001, 10.0, "args in [-1, 1] are multiplied by this, m (RAPS: 1)")
          .Float(PSL_FIELD(C, expl_prob), 0.0, 1.0, "training: probability of a uniformly random primitive")
          .Float(PSL_FIELD(C, expl_noise), 0.0, 10.0, "training: std of the Gaussian noise added to the args")
          .Enum(PSL_FIELD(C, reward), kRapsRewardNames,
                "a primitive's reward: env reward summed over its steps, or 1 if the task succeeded during it")
          .String(PSL_FIELD(C, primitives),
                  "enabled primitives: all, or a comma list of names of the task suite's library (name:N checks "
                  "its argument count)")
          .Bool(PSL_FIELD(C, early_exit), "a goto ends once reached or stalled (RAPS: always its full cap)");
  return table;
}

}  // namespace methods::raps

#include "methods/psl/learn_config.h"

namespace methods::psl {

const harness::ParamTable<PslConfig>& PslParamTable() {
  using C = PslConfig;
  static const auto table =
      harness::ParamTable<C>("psl.")
          .Enum(PSL_FIELD(C, obs), kPslObsNames,
                "learner input: target pose in the ee frame + proprio (CPU default; +object: the stage object's "
                "position too), or 84x84 camera frames")
          .Enum(PSL_FIELD(C, stage_termination), kStageTerminationNames,
                "stage ends on its condition or after seq.stage_timeout steps, or on the timeout alone (Sec. 5.2)")
          .Enum(PSL_FIELD(C, plan), kPlanChoiceNames,
                "plan from the Plan module (llm.* backend, recorded by default) or the task's stored paper plan; "
                "swap_stages, wrong_object, drop_stage: the Plan module's plan made wrong (Fig. C.4)")
          .Int(PSL_FIELD(C, action_repeat), 1, 100, "env steps per agent action (App. D.3.2: 1)");
  return table;
}

}  // namespace methods::psl

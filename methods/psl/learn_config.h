// The `psl` method's own parameters (psl.*): one struct, described once by PslParamTable() (harness/README.md,
// "Declaring parameters"). The Sequencing Module's seq.*, the Plan module's llm.* and the learner's rl.* keys
// are the shared libraries' own tables (methods/seq/config.h, methods/llm/llm_config.h, methods/rl/config.h).
#pragma once

#include "harness/api/param_table.h"
#include "methods/seq/sequencer.h"

namespace methods::psl {

// The learner's input (learn_env.h): the stage target in the end-effector frame + proprioception (with the stage
// object's position in that frame too: state_local+object), every object's world pose + proprioception, or camera
// frames (eye-in-hand, agentview, both).
enum class PslObs { kStateLocal, kStateLocalObject, kStateGlobal, kWrist, kFixed, kWristFixed };
inline constexpr harness::EnumName<PslObs> kPslObsNames[] = {{PslObs::kStateLocal, "state_local"},
                                                             {PslObs::kStateLocalObject, "state_local+object"},
                                                             {PslObs::kStateGlobal, "state_global"},
                                                             {PslObs::kWrist, "wrist"},
                                                             {PslObs::kFixed, "fixed"},
                                                             {PslObs::kWristFixed, "wrist+fixed"}};

// How a stage ends: its condition or seq.stage_timeout, or the timeout alone (Sec. 5.2).
inline constexpr harness::EnumName<seq::StageEndMode> kStageTerminationNames[] = {
    {seq::StageEndMode::kConditionOrTimeout, "condition"}, {seq::StageEndMode::kTimeoutOnly, "timeout"}};

// Which plan the learner follows (learn_plan.h): the Plan module's (llm.* backend), the task's stored paper plan,
// or the Plan module's plan made wrong on purpose, for the bad-plans ablation of the paper's Fig. C.4
// (learn_bad_plan.h says what each does). The wrong plans are values of psl.plan rather than a key of their own
// so that the cells of every existing grid keep their ids (a new key would enter every psl cell's config).
enum class PlanChoice { kLlm, kTask, kSwapStages, kWrongObject, kDropStage };
inline constexpr harness::EnumName<PlanChoice> kPlanChoiceNames[] = {{PlanChoice::kLlm, "llm"},
                                                                     {PlanChoice::kTask, "task"},
                                                                     {PlanChoice::kSwapStages, "swap_stages"},
                                                                     {PlanChoice::kWrongObject, "wrong_object"},
                                                                     {PlanChoice::kDropStage, "drop_stage"}};

struct PslConfig {
  PslObs obs = PslObs::kStateLocal;
  seq::StageEndMode stage_termination = seq::StageEndMode::kConditionOrTimeout;
  PlanChoice plan = PlanChoice::kLlm;
  int action_repeat = 1;  // env steps per agent action (App. D.3.2: 1 is crucial for PSL)

  bool operator==(const PslConfig&) const = default;
};

// The one declaration of every psl.* key.
const harness::ParamTable<PslConfig>& PslParamTable();

}  // namespace methods::psl

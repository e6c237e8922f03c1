// The `raps.*` parameters (methods/raps/README.md): the learner, what it observes, the episode length in
// primitives, the action scale, RAPS's exploration, the reward a primitive returns, which primitives are enabled.
// The learner's own keys are the `rl.*` ones (methods/rl/config.h).
#pragma once

#include <string>

#include "harness/api/param_table.h"
#include "harness/api/params.h"

namespace methods::raps {

// Who learns over the flat [scores | args] action. Only DrQ-v2 for now (the paper's RAPS used DreamerV2).
enum class Learner { kDrQV2 };
inline constexpr harness::EnumName<Learner> kLearnerNames[] = {{Learner::kDrQV2, "drqv2"}};

// The global view: every object's world pose + proprioception, or the fixed `agentview` camera.
enum class RapsObs { kStateGlobal, kFixed, kStateGlobalLocal, kFixedWrist };
inline constexpr harness::EnumName<RapsObs> kRapsObsNames[] = {{RapsObs::kStateGlobal, "state_global"},
                                                               {RapsObs::kFixed, "fixed"},
                                                               {RapsObs::kStateGlobalLocal, "state_global+local"},
                                                               {RapsObs::kFixedWrist, "fixed+wrist"}};

// A primitive's reward: the env's reward summed over its low-level steps, or 1 when the task's success held at
// one of them (RAPS's robosuite setting), else 0.
enum class RapsReward { kSum, kSuccess };
inline constexpr harness::EnumName<RapsReward> kRapsRewardNames[] = {{RapsReward::kSum, "sum"},
                                                                     {RapsReward::kSuccess, "success"}};

struct RapsConfig {
  Learner learner = Learner::kDrQV2;
  RapsObs obs = RapsObs::kStateGlobal;
  int horizon = 0;              // primitives per episode; 0: 5 for a one-stage task, 15 for a multi-stage one
  double action_scale = 1.0;    // args (in [-1, 1]) times this, m (RAPS robosuite: 1)
  double expl_prob = 0.3;       // training: a uniformly random primitive with this probability
  double expl_noise = 0.3;      // training: std of Gaussian noise added to the args (then clipped to [-1, 1])
  RapsReward reward = RapsReward::kSum;
  std::string primitives = "all";  // "all" or a comma list of names (optionally name:N arguments)
  bool early_exit = true;       // a goto ends once reached or stalled (RAPS always runs its 100 iterations)

  bool operator==(const RapsConfig&) const = default;
};

// The one declaration of every `raps.*` key.
const harness::ParamTable<RapsConfig>& RapsParamTable();

}  // namespace methods::raps

// The `e2e.*` parameters: which global view the learner sees, the action repeat and the episode length.
// The learner's own keys are the `rl.*` ones (methods/rl/config.h).
#pragma once

#include <vector>

#include "harness/api/param_table.h"
#include "harness/api/params.h"

namespace methods::e2e {

// The global view: every object's world pose + proprioception, or the fixed `agentview` camera; with `+local`
// / `+wrist` the local view too (paper Fig. C.5): objects in the hand's frame, or the wrist camera.
enum class E2EObs { kStateGlobal, kFixed, kStateGlobalLocal, kFixedWrist };
inline constexpr harness::EnumName<E2EObs> kE2EObsNames[] = {{E2EObs::kStateGlobal, "state_global"},
                                                             {E2EObs::kFixed, "fixed"},
                                                             {E2EObs::kStateGlobalLocal, "state_global+local"},
                                                             {E2EObs::kFixedWrist, "fixed+wrist"}};

struct E2EConfig {
  E2EObs obs = E2EObs::kStateGlobal;
  int action_repeat = 2;  // env steps per agent action (paper: 2 for E2E)
  // Env steps per episode; 0: the task's own (PSL path length, which even the scripted oracle cannot finish from
  // the reset pose: it needs ~4x). 500 is the official E2E's length (README.md, "Horizon").
  int horizon = 500;

  bool operator==(const E2EConfig&) const = default;
};

// The one declaration of every `e2e.*` key.
const harness::ParamTable<E2EConfig>& E2EParamTable();

}  // namespace methods::e2e

// The `scripted` method: a privileged-state oracle per task (oracle_policy.h), evaluated with the shared
// protocol (methods/evaluation.h). It trains nothing; it shows that physics, grasping and success tests are
// sound. README.md in this folder lists its logged metrics and implementation details.
#pragma once

#include <cstdint>

#include "harness/api/param_table.h"
#include "methods/evaluation.h"
#include "methods/method.h"

namespace methods {

MethodInfo ScriptedMethod();

namespace scripted {
// The declared scripted.* parameters, described once by ScriptedParamTable().
struct ScriptedConfig {
  double horizon_scale = 1.0;  // episode length = ceil(task horizon x this) env steps
  bool operator==(const ScriptedConfig&) const = default;
};
const harness::ParamTable<ScriptedConfig>& ScriptedParamTable();

// What one scripted episode did, beyond the protocol's EpisodeOutcome.
struct ScriptedOutcome {
  EpisodeOutcome outcome;             // over horizon * horizon_scale steps (the episode as run)
  bool success_at_task_horizon = false;  // success at some step within the task's own (PSL) horizon
};
// Runs one episode: Reset(seed), then the script for ceil(horizon * horizon_scale) steps (all of them, so
// that a placed object must also stay placed), or until the env terminates.
ScriptedOutcome RunScriptedEpisode(envs::Env& env, uint64_t seed, double horizon_scale);
}  // namespace scripted

}  // namespace methods

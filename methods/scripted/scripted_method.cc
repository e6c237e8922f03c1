#include "methods/scripted/scripted_method.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "methods/scripted/oracle_policy.h"

namespace methods {
namespace scripted {

const harness::ParamTable<ScriptedConfig>& ScriptedParamTable() {
  using C = ScriptedConfig;
  static const auto table = harness::ParamTable<C>("scripted.").Float(
      PSL_FIELD(C, horizon_scale), 1.0, 40.0,
      "episode length = task horizon x this; 1 = PSL's horizon, robosuite's native limit is 1000 steps (the "
      "task-horizon success is logged either way)");
  return table;
}

ScriptedOutcome RunScriptedEpisode(envs::Env& env, uint64_t seed, double horizon_scale) {
  const envs::Obs reset_obs = env.Reset(seed);
  std::unique_ptr<OraclePolicy> policy = MakeOraclePolicy(env, reset_obs);
  const int horizon = env.task().horizon;
  const int steps = static_cast<int>(std::ceil(horizon * horizon_scale));
  ScriptedOutcome result;
  envs::Obs obs = reset_obs;
  for (int t = 0; t < steps; ++t) {
    const envs::StepResult step = env.Step(policy->Act(env, obs));
    obs = step.obs;
    result.outcome.ret += step.reward;
    result.outcome.length += 1;
    result.outcome.success = result.outcome.success || step.success;
    if (t < horizon) result.success_at_task_horizon = result.success_at_task_horizon || step.success;
    if (step.terminated) break;
  }
  result.outcome.stages_completed = policy->stages_completed();
  return result;
}

namespace {

class ScriptedMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override {
    const double scale = ScriptedParamTable().Read(ctx.params).horizon_scale;
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<envs::Env> env = ctx.make_env();
    int64_t index = 0;
    int64_t at_horizon = 0;
    const EpisodeRunner run = [&](envs::Env& e, uint64_t seed) {
      const ScriptedOutcome r = RunScriptedEpisode(e, seed, scale);
      recorder.Metric("scripted.success_at_task_horizon", index++, r.success_at_task_horizon ? 1.0 : 0.0);
      at_horizon += r.success_at_task_horizon ? 1 : 0;
      return r.outcome;
    };
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Evaluate(ctx, *env, run, 0, 0, wall, recorder);
    recorder.Metric("scripted.success_rate_at_task_horizon", 0,
                    index > 0 ? static_cast<double>(at_horizon) / static_cast<double>(index) : 0.0);
    recorder.Metric("scripted.episode_steps", 0, std::ceil(env->task().horizon * scale));
    recorder.Metric("time.cell_s", 0,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
};

}  // namespace
}  // namespace scripted

MethodInfo ScriptedMethod() {
  MethodInfo info;
  info.name = "scripted";
  info.learns = false;
  info.doc = "privileged-state oracle scripts (grasp, carry, place, release; door: grasp, turn, pull) via the OSC";
  info.params = scripted::ScriptedParamTable().Specs();
  info.make = [] { return std::make_unique<scripted::ScriptedMethodImpl>(); };
  return info;
}

}  // namespace methods

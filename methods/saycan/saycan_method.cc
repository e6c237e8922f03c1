#include "methods/saycan/saycan_method.h"

#include <fmt/format.h>

#include <chrono>
#include <limits>
#include <memory>

#include "methods/evaluation.h"
#include "methods/llm/llm_config.h"
#include "methods/saycan/saycan_plan.h"
#include "methods/saycan/saycan_skills.h"
#include "methods/seq/config.h"
#include "methods/seq/sequencer.h"

namespace methods {
namespace {

class SayCanMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override {
    const auto start = std::chrono::steady_clock::now();
    seq::SeqConfig seq_config = seq::SeqParamTable().Read(ctx.params);
    // The primitives end their own stages (done, or failed): no stage timeout cuts a skill short.
    seq_config.stage_timeout = std::numeric_limits<int>::max();
    const saycan::SkillConfig skills = saycan::SkillParamTable().Read(ctx.params);
    std::unique_ptr<envs::Env> env = ctx.make_env();
    // Plan once per cell (temperature 0: the plan depends on the task description only).
    const saycan::SayCanPlan plan = saycan::MakeSayCanPlan(env->task(), ctx.params);
    for (const auto& [key, value] : plan.metrics) recorder.Metric(key, 0, value);
    std::unique_ptr<seq::Sequencer> sequencer;
    if (plan) sequencer = std::make_unique<seq::Sequencer>(env.get(), plan.steps, seq_config);

    int64_t index = 0;
    std::map<std::string, double> seq_totals;
    std::map<std::string, double> descent_ends;
    const EpisodeRunner run = [&](envs::Env& e, uint64_t seed) {
      const int64_t i = index++;
      if (!plan) {
        // No plan to execute: the episode runs nothing and fails for the planning reason.
        e.Reset(seed);
        recorder.Metric("fail." + saycan::AsString(plan.failure), i, 1.0);
        return EpisodeOutcome{};
      }
      if (&e != env.get()) throw std::logic_error("saycan: Evaluate ran on another env than the Sequencer's");
      const saycan::SayCanEpisode ep = saycan::RunSayCanEpisode(*sequencer, seed, skills);
      if (!ep.failure.empty()) recorder.Metric("fail." + ep.failure, i, 1.0);
      for (const auto& [key, value] : ep.seq_metrics)
        if (key.rfind("seq.stage", 0) != 0) seq_totals[key] += value;
      for (const std::string& end : ep.descent_ends) descent_ends[end] += 1;
      recorder.Heartbeat();
      return ep.outcome;
    };
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Evaluate(ctx, *env, run, 0, 0, wall, recorder);
    // Cell totals: the Sequencer's IK / planner failures, how the descents ended.
    for (const auto& [key, value] : seq_totals) recorder.Metric(key, 0, value);
    for (const auto& [end, count] : descent_ends) recorder.Metric("saycan.descent_end." + end, 0, count);
    recorder.Metric("time.cell_s", 0, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
};

}  // namespace

MethodInfo SayCanMethod() {
  std::vector<harness::ParamSpec> params;
  auto append = [&params](std::vector<harness::ParamSpec> more) {
    for (auto& p : more) params.push_back(std::move(p));
  };
  append(saycan::SkillParamTable().Specs());
  append(seq::SeqParamTable().Specs());
  append(llm::LlmParams());
  MethodInfo info{"saycan",
          "SayCan baseline: LLM plan over the skill library, sequencer to each skill's target, scripted pick/place "
          "(seq.stage_timeout unused)",
          std::move(params), [] { return std::make_unique<SayCanMethodImpl>(); }};
  info.learns = false;
  return info;
}

}  // namespace methods

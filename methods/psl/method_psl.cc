#include "methods/psl/method_psl.h"

#include <fmt/format.h>

#include <cstdio>

#include "methods/llm/llm_config.h"
#include "methods/psl/learn_bad_plan.h"
#include "methods/psl/learn_config.h"
#include "methods/psl/learn_env.h"
#include "methods/psl/learn_plan.h"
#include "methods/rl/config.h"
#include "methods/rl/trainer.h"
#include "methods/seq/config.h"

namespace methods {
namespace {

class PslMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override {
    const rl::DrQV2Config cfg = rl::ConfigFromParams(ctx.params);
    const seq::SeqConfig seq_config = seq::SeqParamTable().Read(ctx.params);
    psl::PslEnvOptions opt;
    opt.psl = psl::PslParamTable().Read(ctx.params);
    opt.image_size = cfg.image_size;
    opt.frame_stack = cfg.frame_stack;
    // Plan once per cell: the plan depends on the task description only (temperature 0).
    const envs::TaskInfo task = ctx.make_env()->task();
    const psl::LearnPlan plan = psl::PlanForLearning(task, opt.psl.plan, ctx.params);
    for (const auto& [key, value] : plan.metrics) recorder.Metric(key, 0, value);
    // The worker's output is the cell's log: say which plan this cell follows.
    fmt::print(stderr, "psl: task {}: psl.plan={}: {} stages from {}: {}\n", task.name,
               harness::NameOf(psl::kPlanChoiceNames, opt.psl.plan), plan.steps.size(), plan.source,
               psl::DescribePlan(task, plan.steps));
    std::fflush(stderr);
    auto make = [plan, seq_config, opt](std::unique_ptr<envs::Env> env) -> std::unique_ptr<rl::AgentEnv> {
      return std::make_unique<psl::PslAgentEnv>(std::move(env), plan.steps, seq_config, opt);
    };
    rl::Train(ctx, cfg, rl::TrainerOptions{opt.psl.action_repeat}, make, recorder);
  }
};

}  // namespace

MethodInfo PslMethod() {
  std::vector<harness::ParamSpec> params = psl::PslParamTable().Specs();
  auto append = [&params](std::vector<harness::ParamSpec> more) {
    for (auto& p : more) params.push_back(std::move(p));
  };
  append(seq::SeqParamTable().Specs());
  append(llm::LlmParams());
  append(rl::RlParamSpecs());
  MethodInfo info{"psl", "Plan-Seq-Learn: LLM plan, sequencer to each stage's target, one DrQ-v2 policy for all stages",
                  std::move(params), [] { return std::make_unique<PslMethodImpl>(); }};
  info.check_cell = psl::CheckPslCell;
  return info;
}

}  // namespace methods

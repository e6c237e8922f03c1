#include "methods/psl/method_psl.h"

#include <fmt/format.h>

#include "methods/llm/llm_config.h"
#include "methods/psl/learn_env.h"
#include "methods/psl/learn_plan.h"
#include "methods/rl/config.h"
#include "methods/rl/trainer.h"

namespace methods {
namespace {

class PslMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override {
    const rl::DrQV2Config cfg = rl::ConfigFromParams(ctx.params);
    const psl::SeqConfig seq = psl::SeqConfigFromParams(ctx.params);
    psl::PslEnvOptions opt;
    opt.obs = ctx.params.GetString("psl.obs");
    opt.stage_end = ctx.params.GetString("psl.stage_termination") == "timeout" ? psl::StageEndMode::kTimeoutOnly
                                                                               : psl::StageEndMode::kConditionOrTimeout;
    opt.action_repeat = static_cast<int>(ctx.params.GetInt("psl.action_repeat"));
    opt.image_size = cfg.image_size;
    opt.frame_stack = cfg.frame_stack;
    // Plan once per cell: the plan depends on the task description only (temperature 0).
    const psl::LearnPlan plan = psl::PlanForLearning(ctx.make_env()->task(), ctx.params);
    for (const auto& [key, value] : plan.metrics) recorder.Metric(key, 0, value);
    auto make = [plan, seq, opt](std::unique_ptr<envs::Env> env) -> std::unique_ptr<rl::AgentEnv> {
      return std::make_unique<psl::PslAgentEnv>(std::move(env), plan.steps, seq, opt);
    };
    rl::Train(ctx, cfg, rl::TrainerOptions{opt.action_repeat}, make, recorder);
  }
};

}  // namespace

MethodInfo PslMethod() {
  using namespace harness;
  std::vector<ParamSpec> params = {
      ChoiceParam("psl.obs", "state_local", {"state_local", "state_global", "wrist", "fixed", "wrist+fixed"},
                  "learner input: target pose in the ee frame + proprio (CPU default), or 84x84 camera frames"),
      ChoiceParam("psl.stage_termination", "condition", {"condition", "timeout"},
                  "stage ends on its condition or after seq.stage_timeout steps, or on the timeout alone (Sec. 5.2)"),
      ChoiceParam("psl.plan", "llm", {"llm", "task"},
                  "plan from the Plan module (llm.* backend, recorded by default) or the task's stored paper plan"),
      IntParam("psl.action_repeat", 1, 1, 100, "env steps per agent action (App. D.3.2: 1)"),
  };
  auto append = [&params](std::vector<ParamSpec> more) {
    for (auto& p : more) params.push_back(std::move(p));
  };
  append(psl::SeqParams());
  append(llm::LlmParams());
  append(rl::RlParamSpecs());
  return {"psl", "Plan-Seq-Learn: LLM plan, sequencer to each stage's target, one DrQ-v2 policy for all stages",
          std::move(params), [] { return std::make_unique<PslMethodImpl>(); }};
}

}  // namespace methods

#include "methods/e2e/e2e_method.h"

#include "methods/e2e/e2e_env.h"
#include "methods/rl/config.h"
#include "methods/rl/trainer.h"

namespace methods {
namespace {

class E2EMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override {
    const rl::DrQV2Config cfg = rl::ConfigFromParams(ctx.params);
    e2e::E2EEnvOptions opt;
    opt.obs = ctx.params.GetString("e2e.obs");
    opt.action_repeat = static_cast<int>(ctx.params.GetInt("e2e.action_repeat"));
    opt.horizon = static_cast<int>(ctx.params.GetInt("e2e.horizon"));
    opt.image_size = cfg.image_size;
    opt.frame_stack = cfg.frame_stack;
    auto make = [opt](std::unique_ptr<envs::Env> env) -> std::unique_ptr<rl::AgentEnv> {
      return std::make_unique<e2e::E2EAgentEnv>(std::move(env), opt);
    };
    rl::Train(ctx, cfg, rl::TrainerOptions{opt.action_repeat}, make, recorder);
  }
};

}  // namespace

MethodInfo E2EMethod() {
  using namespace harness;
  std::vector<ParamSpec> params = {
      ChoiceParam("e2e.obs", "state_global", {"state_global", "fixed"},
                  "global view: every object's world pose + proprioception, or the agentview camera"),
      IntParam("e2e.action_repeat", 2, 1, 100, "env steps per agent action (paper: 2 for E2E)"),
      IntParam("e2e.horizon", 0, 0, 100000,
               "env steps per episode; 0 = the task's horizon (official E2E used 500)"),
  };
  for (auto& p : rl::RlParamSpecs()) params.push_back(std::move(p));
  return {"e2e", "DrQ-v2 end to end on the global view (state or agentview camera) over the whole task",
          std::move(params), [] { return std::make_unique<E2EMethodImpl>(); }};
}

}  // namespace methods

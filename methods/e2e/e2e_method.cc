#include "methods/e2e/e2e_method.h"

#include "methods/e2e/e2e_config.h"
#include "methods/e2e/e2e_env.h"
#include "methods/rl/config.h"
#include "methods/rl/trainer.h"

namespace methods {
namespace {

class E2EMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override {
    const rl::DrQV2Config cfg = rl::ConfigFromParams(ctx.params);
    const e2e::E2EConfig e2e = e2e::E2EParamTable().Read(ctx.params);
    e2e::E2EEnvOptions opt;
    opt.obs = e2e.obs;
    opt.action_repeat = e2e.action_repeat;
    opt.horizon = e2e.horizon;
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
  std::vector<harness::ParamSpec> params = e2e::E2EParamTable().Specs();
  for (auto& p : rl::RlParamSpecs()) params.push_back(std::move(p));
  return {"e2e", "DrQ-v2 end to end on the global view (state or agentview camera) over the whole task",
          std::move(params), [] { return std::make_unique<E2EMethodImpl>(); }};
}

}  // namespace methods

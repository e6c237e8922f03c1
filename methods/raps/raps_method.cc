#include "methods/raps/raps_method.h"

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "envs/registry.h"
#include "methods/raps/action.h"
#include "methods/raps/raps_config.h"
#include "methods/raps/raps_env.h"
#include "methods/rl/config.h"
#include "methods/rl/trainer.h"

namespace methods {
namespace {

class RapsMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override {
    const rl::DrQV2Config cfg = rl::ConfigFromParams(ctx.params);
    raps::RapsEnvOptions opt;
    opt.config = raps::RapsParamTable().Read(ctx.params);
    opt.image_size = cfg.image_size;
    opt.frame_stack = cfg.frame_stack;
    const raps::Selection sel = raps::CheckedSelection(ctx.make_env()->task(), opt.config.primitives);
    auto make = [opt](std::unique_ptr<envs::Env> env) -> std::unique_ptr<rl::AgentEnv> {
      return std::make_unique<raps::RapsAgentEnv>(std::move(env), opt);
    };
    rl::TrainerOptions train;
    train.action_repeat = 1;  // one agent step = one primitive
    const uint64_t seed = ctx.seed;
    train.explore = [sel, c = opt.config, seed](std::vector<float>* action, int64_t step) {
      raps::Explore(action, *sel.library, sel.enabled, c.expl_prob, c.expl_noise, seed, step);
    };
    switch (opt.config.learner) {
      case raps::Learner::kDrQV2:
        rl::Train(ctx, cfg, train, make, recorder);
        break;
    }
  }
};

// The suite of a task, from a built env once per task name (grid loads check many cells of few tasks).
std::string SuiteOf(const std::string& task) {
  static std::mutex mu;
  static std::map<std::string, std::string> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(task);
  if (it == cache.end()) it = cache.emplace(task, envs::MakeEnv(task)->task().suite).first;
  return it->second;
}

}  // namespace

namespace raps {

std::optional<ParamProblem> CheckRapsCell(const std::string& task, const harness::ParamSet& params) {
  const Selection s = SelectPrimitives(task, SuiteOf(task), params.GetString("raps.primitives"));
  if (s.ok()) return std::nullopt;
  return ParamProblem{s.key, s.error};
}

}  // namespace raps

MethodInfo RapsMethod() {
  std::vector<harness::ParamSpec> params = raps::RapsParamTable().Specs();
  for (auto& p : rl::RlParamSpecs()) params.push_back(std::move(p));
  MethodInfo info{"raps", "RAPS: RL over parameterized action primitives, one agent step per primitive (DrQ-v2 learner)",
                  std::move(params), [] { return std::make_unique<RapsMethodImpl>(); }};
  info.check_cell = raps::CheckRapsCell;
  return info;
}

}  // namespace methods

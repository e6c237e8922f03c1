// The E2E view of a task (paper Sec. 4.2-4.3; methods/e2e/README.md): the global observation (state_global: every
// object's world pose + proprioception; or the fixed `agentview` camera), `action_repeat` env steps per
// agent action with rewards summed, and the episode truncated after `horizon` env steps (bootstrapped).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "methods/e2e/e2e_config.h"
#include "methods/rl/agent_env.h"

namespace methods::e2e {

struct E2EEnvOptions {
  E2EObs obs = E2EObs::kStateGlobal;
  int action_repeat = 2;
  int horizon = 0;                   // env steps per episode; 0: the task's own horizon
  int image_size = 84;
  int frame_stack = 3;
};

class E2EAgentEnv final : public rl::AgentEnv {
 public:
  E2EAgentEnv(std::unique_ptr<envs::Env> env, const E2EEnvOptions& options);
  const rl::ObsSpec& spec() const override { return spec_; }
  int action_dim() const override { return env_->task().action_dim; }
  rl::Observation Reset(uint64_t seed) override;
  rl::AgentStep Step(const std::vector<float>& action) override;
  int64_t episode_agent_steps() const override {
    return (horizon_ + options_.action_repeat - 1) / options_.action_repeat;
  }
  envs::Env& env() override { return *env_; }

 private:
  rl::Observation Observe(const envs::Obs& obs) const;

  std::unique_ptr<envs::Env> env_;
  E2EEnvOptions options_;
  std::vector<std::string> cameras_;
  rl::ObsSpec spec_;
  int horizon_ = 0;
};

}  // namespace methods::e2e

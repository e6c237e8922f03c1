// A task as the RAPS learner sees it: one agent action = one whole primitive (action.h picks it, executor.h runs
// it), the primitive's reward (summed env reward, or success during it) and success OR-ed over its low-level
// steps, and the episode truncated after `horizon` primitives (bootstrapped). Observations: the global state, or
// the fixed camera rendered once per primitive.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "methods/raps/executor.h"
#include "methods/raps/library.h"
#include "methods/raps/raps_config.h"
#include "methods/rl/agent_env.h"

namespace methods::raps {

// Primitives per episode for `task` under `horizon` (0: 5 for a task of at most one plan stage, else 15).
int HorizonFor(const envs::TaskInfo& task, int horizon);

// The library for a task's suite and the primitives `primitives` (raps.primitives) enables in it. When they do not
// fit, `library` or `enabled` is empty and `key` ("task" or "raps.primitives") and `error` say why.
struct Selection {
  const Library* library = nullptr;
  std::vector<int> enabled;
  std::string key;
  std::string error;
  bool ok() const { return error.empty(); }
};
Selection SelectPrimitives(const std::string& task, const std::string& suite, const std::string& primitives);
// The selection for `task`; throws std::invalid_argument "KEY: why" when it does not fit.
Selection CheckedSelection(const envs::TaskInfo& task, const std::string& primitives);

struct RapsEnvOptions {
  RapsConfig config;
  int image_size = 84;   // fixed camera
  int frame_stack = 3;
};

class RapsAgentEnv final : public rl::AgentEnv {
 public:
  RapsAgentEnv(std::unique_ptr<envs::Env> env, const RapsEnvOptions& options);
  const rl::ObsSpec& spec() const override { return spec_; }
  int action_dim() const override { return selection_.library->action_dim(); }
  rl::Observation Reset(uint64_t seed) override;
  rl::AgentStep Step(const std::vector<float>& action) override;
  int64_t episode_agent_steps() const override { return horizon_; }
  // raps.share.<primitive>: the share of this episode's primitives that were it; raps.env_steps: low-level steps.
  std::map<std::string, double> EpisodeMetrics() const override;
  envs::Env& env() override { return *env_; }

  const Selection& selection() const { return selection_; }
  int horizon() const { return horizon_; }
  const envs::Obs& last_obs() const { return executor_.obs(); }  // after the last primitive (or the reset)

 private:
  rl::Observation Observe(const envs::Obs& obs);

  std::unique_ptr<envs::Env> env_;
  RapsEnvOptions options_;
  Selection selection_;
  Executor executor_;
  std::vector<std::string> cameras_;
  rl::ObsSpec spec_;
  int horizon_ = 0;
  int primitives_done_ = 0;
  int env_steps_ = 0;
  std::vector<int> counts_;  // per library primitive, this episode
};

}  // namespace methods::raps

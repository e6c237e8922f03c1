// The Learning Module's view of a task (paper Sec. 3.5, App. D.3): the Sequencer moves the robot to each
// stage's target, and one DrQ-v2 policy acts between moves on local observations, with the env's own reward
// and no stage id. The episode ends at the task horizon (PSL's path length, 25 env steps per stage) and
// bootstraps; stage changes happen inside Step (the official code teleports inside env.step).
//
// Observations (psl.obs): `wrist` (eye-in-hand RGB), `fixed` (agentview RGB), `wrist+fixed` (both, side by
// side on the channel axis), `state_local` (the current stage's target pose, as Seq estimated it with its
// noise, in the end-effector frame: position 3 + quaternion 4, then proprioception 22; the CPU analogue of
// the wrist view), `state_global` (every object's world pose + proprioception, as e2e).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "methods/psl/seq_sequencer.h"
#include "methods/rl/agent_env.h"

namespace methods::psl {

struct PslEnvOptions {
  std::string obs = "state_local";
  StageEndMode stage_end = StageEndMode::kConditionOrTimeout;
  int action_repeat = 1;  // App. D.3.2: action repeat 1 is crucial for PSL
  int image_size = 84;
  int frame_stack = 3;
};

class PslAgentEnv final : public rl::AgentEnv {
 public:
  PslAgentEnv(std::unique_ptr<envs::Env> env, std::vector<SeqStep> plan, const SeqConfig& seq,
              const PslEnvOptions& options);
  const rl::ObsSpec& spec() const override { return spec_; }
  int action_dim() const override { return env_->task().action_dim; }
  rl::Observation Reset(uint64_t seed) override;
  rl::AgentStep Step(const std::vector<float>& action) override;
  int64_t episode_agent_steps() const override {
    return (env_->task().horizon + options_.action_repeat - 1) / options_.action_repeat;
  }
  int stages_completed() const override { return seq_->stages_completed(); }
  std::map<std::string, double> EpisodeMetrics() const override { return seq_->Metrics(); }
  envs::Env& env() override { return *env_; }
  const Sequencer& sequencer() const { return *seq_; }

 private:
  rl::Observation Observe(const envs::Obs& obs) const;

  std::unique_ptr<envs::Env> env_;
  std::unique_ptr<Sequencer> seq_;
  PslEnvOptions options_;
  std::vector<std::string> cameras_;
  rl::ObsSpec spec_;
};

// state_local: the target pose in the end-effector frame (7) followed by proprioception (22).
constexpr int kStateLocalDim = 7 + 22;
std::vector<float> LocalState(const TargetPose& target, const envs::Obs& obs);

}  // namespace methods::psl

// The Learning Module's view of a task (paper Sec. 3.5, App. D.3): the Sequencer moves the robot to each
// stage's target, and one DrQ-v2 policy acts between moves on local observations, with the env's own reward
// and no stage id. The episode ends at the task horizon (PSL's path length, 25 env steps per stage) and
// bootstraps; stage changes happen inside Step (the official code teleports inside env.step).
//
// Observations (psl.obs): `wrist` (eye-in-hand RGB), `fixed` (agentview RGB), `wrist+fixed` (both, side by
// side on the channel axis), `state_local` (the current stage's target pose, as Seq estimated it with its
// noise, in the end-effector frame: position 3 + quaternion 4, then proprioception 22; the CPU analogue of
// the wrist view), `state_local+object` (state_local with the stage object's position in the end-effector frame
// between the target and proprioception), `state_global` (every object's world pose + proprioception, as e2e).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "methods/psl/learn_config.h"
#include "methods/rl/agent_env.h"
#include "methods/seq/sequencer.h"

namespace methods::psl {

struct PslEnvOptions {
  PslConfig psl;          // psl.obs, psl.stage_termination, psl.action_repeat (psl.plan is the caller's)
  int image_size = 84;    // camera frames: pixels per side (rl.image_size)
  int frame_stack = 3;    // camera frames stacked per observation (rl.frame_stack)
};

class PslAgentEnv final : public rl::AgentEnv {
 public:
  PslAgentEnv(std::unique_ptr<envs::Env> env, std::vector<seq::SeqStep> plan, const seq::SeqConfig& seq_config,
              const PslEnvOptions& options);
  const rl::ObsSpec& spec() const override { return spec_; }
  int action_dim() const override { return env_->task().action_dim; }
  rl::Observation Reset(uint64_t seed) override;
  rl::AgentStep Step(const std::vector<float>& action) override;
  int64_t episode_agent_steps() const override {
    return (env_->task().horizon + options_.psl.action_repeat - 1) / options_.psl.action_repeat;
  }
  int stages_completed() const override { return seq_->stages_completed(); }
  std::map<std::string, double> EpisodeMetrics() const override { return seq_->Metrics(); }
  envs::Env& env() override { return *env_; }
  const seq::Sequencer& sequencer() const { return *seq_; }

 private:
  rl::Observation Observe(const envs::Obs& obs) const;

  std::unique_ptr<envs::Env> env_;
  std::unique_ptr<seq::Sequencer> seq_;
  PslEnvOptions options_;
  std::vector<std::string> cameras_;
  int reset_steps_ = 0;  // env steps the first stage's move took inside Reset; the first Step reports them
  rl::ObsSpec spec_;
};

// state_local: the target pose in the end-effector frame (7) followed by proprioception (22).
constexpr int kStateLocalDim = 7 + 22;
std::vector<float> LocalState(const seq::TargetPose& target, const envs::Obs& obs);

// state_local+object: the target pose (7), then the stage object's position (3), both in the end-effector frame,
// then proprioception (22). The object is the one the stage grasps, or for a place stage the one it holds (the
// Sequencer's stage_object()); zeros when the stage has none (a door). state_local hides where the object sits in
// the hand or beside a clamped pre-pose, which a wrist camera shows (envs/metaworld/README.md, "Table C.2 at
// quick"); the position is the simulator's, as the oracle poses are.
constexpr int kStateLocalObjectDim = 7 + 3 + 22;
std::vector<float> LocalObjectState(const seq::TargetPose& target, const std::optional<Eigen::Vector3d>& object_pos_w,
                                    const envs::Obs& obs);

}  // namespace methods::psl

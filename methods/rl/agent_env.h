// An Env as a learner sees it: observations already in the learner's form (state vector or one uint8 frame),
// action repeat applied, rewards summed. `e2e` and `psl` each implement one (global view; sequencer + local view).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"
#include "methods/rl/obs_spec.h"

namespace methods::rl {

// The outcome of one agent step (action_repeat env steps, fewer if the episode ended).
struct AgentStep {
  Observation obs;
  double reward = 0;        // env rewards summed over the repeats
  bool success = false;     // the task's success test held at some env step of this agent step
  bool terminated = false;  // true terminal state: the value does not bootstrap
  bool truncated = false;   // time limit: the episode ends, the value bootstraps
  int env_steps = 0;        // env steps taken
};

class AgentEnv {
 public:
  virtual ~AgentEnv() = default;
  virtual const ObsSpec& spec() const = 0;
  virtual int action_dim() const = 0;
  // Starts an episode (env.Reset(seed) plus whatever the method does before the first action).
  virtual Observation Reset(uint64_t seed) = 0;
  // Applies one agent action in [-1, 1]^action_dim.
  virtual AgentStep Step(const std::vector<float>& action) = 0;
  // The most agent steps one episode takes (its horizon over the action repeat, rounded up); 0 when unknown.
  // Sizes schedules given as a share of the training budget (rl.stddev_schedule "linear(1,0.1,50%)").
  virtual int64_t episode_agent_steps() const { return 0; }
  // Plan stages completed so far in this episode (0 for methods without stages).
  virtual int stages_completed() const { return 0; }
  // Numbers about the episode that just ended (e.g. the sequencer's seq.* statistics); the trainer records
  // their means over the training episodes between two evaluation points.
  virtual std::map<std::string, double> EpisodeMetrics() const { return {}; }
  // The wrapped env (the evaluation protocol is handed this instance).
  virtual envs::Env& env() = 0;
};

// Wraps a fresh Env (owned from then on) into the method's AgentEnv.
using AgentEnvFactory = std::function<std::unique_ptr<AgentEnv>(std::unique_ptr<envs::Env>)>;

}  // namespace methods::rl

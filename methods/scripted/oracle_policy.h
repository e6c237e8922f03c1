// Scripted oracles on privileged state (Env::GetState, TaskInfo): one short script per task family, driven
// through the task's controller with ordinary env Steps (robosuite: the OSC; Meta-World: the Sawyer's mocap) with
// no teleporting and no welds: objects are held by the finger pads.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "envs/env.h"

namespace methods::scripted {

// The script of one episode: reads the env's privileged state each step and returns the next action.
class OraclePolicy {
 public:
  virtual ~OraclePolicy() = default;
  // The next action (robosuite: 7-D OSC_POSE delta + gripper; Meta-World: 4-D mocap delta + gripper) for the
  // state `env` is in now; `obs` is its latest Obs.
  virtual Eigen::VectorXd Act(const envs::Env& env, const envs::Obs& obs) = 0;
  // Plan stages the script has finished so far (grasp: held and lifted 1 cm; place: released over the target).
  virtual int stages_completed() const = 0;
};

// The script for env's task, built right after env.Reset() (reset_obs is what Reset returned).
// Throws std::invalid_argument for a task that has no script.
std::unique_ptr<OraclePolicy> MakeOraclePolicy(const envs::Env& env, const envs::Obs& reset_obs);

}  // namespace methods::scripted

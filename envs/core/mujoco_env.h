// The generic MuJoCo implementation of envs::Env: Panda + OSC_POSE + gripper + cameras around a Task.
//
// Build: AssembleMjcf(task) (model_builder.h) is compiled, then task->Bind fills TaskInfo ids.
// Reset(seed): mj_resetData; arm joints q0 + N(0, 0.02); fingers open; gripper state 0; task->InitializeEpisode;
//   mj_forward; q_init (the OSC posture target) = the arm joints now.
// Step(a): a is 7-D (dx dy dz rx ry rz, gripper), non-finite -> std::invalid_argument, clipped to [-1,1]; the OSC
//   goal is set once, then 25 substeps of 2 ms (20 Hz) recompute torques from mj_step1's kinematics and
//   inertia (mj_step2 integrates); then task->AfterStep, Reward, Success. A MuJoCo instability warning (bad
//   qpos/qvel/qacc) or non-finite state ends the episode: terminated = true, error says why. Later Steps of that
//   episode return the same terminated result without simulating.
// Between calls the mjData always holds position/velocity-stage results for its current state.
#pragma once

#include <memory>

#include "envs/core/task.h"
#include "envs/env.h"

namespace envs {

// Builds the model for `task` and wraps it as an Env (ready for Reset). Throws std::runtime_error when the
// assembled MJCF does not compile (message names the task) and std::invalid_argument from task->Bind.
std::unique_ptr<Env> MakeMujocoEnv(std::unique_ptr<Task> task);

// Control timing (tasks.md §2.1).
constexpr double kControlHz = 20.0;
constexpr double kSimTimestep = 0.002;
constexpr int kSubstepsPerStep = 25;

}  // namespace envs

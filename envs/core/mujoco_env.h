// The generic MuJoCo implementation of envs::Env: the task's robot (robot.h) + its controller + gripper + cameras
// around a Task.
//
// Build: the task's robot and controller are looked up (RobotPlacement), AssembleMjcf(task, robot) (model_builder.h)
//   is compiled, then task->Bind fills TaskInfo ids and the robot's names are resolved into Env::robot().
// Reset(seed): mj_resetData; arm joints q0 + N(0, sigma) (the robot's); fingers open; a mocap body is put at the
//   hand; gripper state 0; task->InitializeEpisode; mj_forward; the controller's reset (the OSC's posture target =
//   the arm joints now).
// Step(a): a has action_dim entries (the controller's arm dims, then the gripper); non-finite ->
//   std::invalid_argument; clipped to [-1,1]; the controller's goal is set once, then the task's substeps
//   (Task::Physics: robosuite 25 of 2 ms, 20 Hz; Meta-World 5 of 2.5 ms) apply it from mj_step1's kinematics and inertia (mj_step2 integrates); then task->AfterStep, Reward, Success.
//   A MuJoCo instability warning (bad qpos/qvel/qacc) or non-finite state ends the episode: terminated = true,
//   error says why. Later Steps of that episode return the same terminated result without simulating.
// Between calls the mjData always holds position/velocity-stage results for its current state.
#pragma once

#include <memory>

#include "envs/core/task.h"
#include "envs/env.h"

namespace envs {

// Builds the model for `task` and wraps it as an Env (ready for Reset). Throws std::runtime_error when the
// assembled MJCF does not compile (message names the task) and std::invalid_argument from task->Bind, for an
// unknown robot or a controller the robot does not offer.
std::unique_ptr<Env> MakeMujocoEnv(std::unique_ptr<Task> task);

// robosuite's control timing (20 Hz control, 2 ms physics): PhysicsOptions' defaults (task.h).
constexpr double kControlHz = 20.0;
constexpr double kSimTimestep = 0.002;
constexpr int kSubstepsPerStep = 25;

}  // namespace envs

// A minimal reference task for envs/core itself: a robosuite-sized table (top at z 0.8) with one free 4 cm red
// cube at its centre. Used by tests/envs_core and as `--task Core-TableCube` of `psl-harness render` and
// `bench env`, so the core can be checked without any suite. Success: cube lifted 4 cm above the table top.
#pragma once

#include <memory>
#include <string>

#include "envs/core/task.h"

namespace envs {

constexpr const char* kTableCubeTaskName = "Core-TableCube";
std::unique_ptr<Task> MakeTableCubeTask();

// A registered task (envs/registry.h) or the core reference task by name; throws std::invalid_argument for
// an unknown name. For tools that must work before or without a suite (render, bench env).
std::unique_ptr<Env> MakeEnvOrCoreTask(const std::string& name);

}  // namespace envs

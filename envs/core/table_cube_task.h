// A minimal reference task for envs/core itself: a robosuite-sized table (top at z 0.8) with one free 4 cm red
// cube at its centre, for either robot: "Core-TableCube" with the Panda (OSC pose, base as in robosuite's table
// tasks) and "Core-TableCube-FreeHand" with the mocap-driven free hand (mocap pose; its grip site starts where
// the Panda's does, about 0.19 m above the table). Used by tests/envs_core and as `--task` of `psl-harness render`
// and `bench env`, so the core can be checked without any suite. Success: cube lifted 4 cm above the table top.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "envs/core/task.h"

namespace envs {

constexpr const char* kTableCubeTaskName = "Core-TableCube";
constexpr const char* kTableCubeFreeHandTaskName = "Core-TableCube-FreeHand";
// robot: "panda" or "free_hand" (robot.h); throws std::invalid_argument for another.
std::unique_ptr<Task> MakeTableCubeTask(const std::string& robot = "panda");
// The core task names: {kTableCubeTaskName, kTableCubeFreeHandTaskName}.
std::vector<std::string> CoreTaskNames();

// A registered task (envs/registry.h) or a core reference task by name; throws std::invalid_argument for
// an unknown name. For tools that must work before or without a suite (render, bench env).
std::unique_ptr<Env> MakeEnvOrCoreTask(const std::string& name);

}  // namespace envs

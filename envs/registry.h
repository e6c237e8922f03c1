// The task registry: every task name the harness can run, and how to build it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"

namespace envs {

// All registered task names, sorted (e.g. "RS-Can", "RS-Door", ...).
std::vector<std::string> TaskNames();
// A registered name, or one with valid options (TaskOptionError).
bool HasTask(const std::string& name);
// Builds a fresh Env of the named task. Throws std::invalid_argument naming the task and the nearest valid name,
// or what is wrong with its options.
std::unique_ptr<Env> MakeEnv(const std::string& name);

// Task options follow the registered name after '@', as key=value: "MW-Hammer@goal=7" runs Meta-World's MT1 goal
// 7 in every episode (0-49; without it each episode draws its goal from the reset seed). The only key is `goal`,
// on Meta-World tasks only.
struct TaskRef {
  std::string base;  // the registered name, e.g. "MW-Hammer"
  int goal = -1;     // the fixed MT1 goal index, or -1 (drawn per episode)
};
// Throws std::invalid_argument naming the task, the option and what would be valid. The base name is not
// checked against the registry.
TaskRef ParseTaskRef(const std::string& name);
// "" when `name`'s options are valid (or it has none), else why not (ParseTaskRef's message).
std::string TaskOptionError(const std::string& name);
// A factory for MakeEnv(name), validated now.
EnvFactory MakeEnvFactory(const std::string& name);

}  // namespace envs

// The task registry: every task name the harness can run, and how to build it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"

namespace envs {

// All registered task names, sorted (e.g. "RS-Can", "RS-Door", ...).
std::vector<std::string> TaskNames();
bool HasTask(const std::string& name);
// Builds a fresh Env of the named task. Throws std::invalid_argument naming the task and the nearest valid name.
std::unique_ptr<Env> MakeEnv(const std::string& name);
// A factory for MakeEnv(name), validated now.
EnvFactory MakeEnvFactory(const std::string& name);

}  // namespace envs

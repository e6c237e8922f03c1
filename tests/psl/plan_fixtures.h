// Helpers for the psl plan tests: a registered task's TaskInfo, the psl method's default parameters, and a folder
// of recorded answers in which one answer is edited.
#pragma once

#include <filesystem>
#include <string>

#include "envs/env.h"
#include "harness/api/params.h"
#include "methods/psl/learn_config.h"

namespace methods::psl::testing {

// The TaskInfo of a registered task (envs::MakeEnv).
envs::TaskInfo Task(const std::string& name);
// Every parameter the psl method declares, at its default, with psl.plan = `plan`.
harness::ParamSet PslDefaults(PlanChoice plan = PlanChoice::kLlm);
// A fresh folder `name` under the test's scratch dir holding a copy of prompts/recorded/gpt-4/<task>.json in which
// `from` is replaced by `to` in the answer text; returns the folder (for llm.store).
std::filesystem::path EditedStore(const std::string& name, const std::string& task, const std::string& from,
                                  const std::string& to);

}  // namespace methods::psl::testing

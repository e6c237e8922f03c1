// SayCan's plans (paper App. E.4): the answer is "a list of robot skills" from the suite's skill library
// (prompts/saycan_skills.yaml). Each item is matched to a library skill; "X" in a skill ("put can on/in X")
// binds to the rest of the item ("bin 1"). Items that are not library skills are dropped with a reason,
// like PSL's hallucination filter.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "envs/env.h"
#include "methods/llm/backend.h"
#include "methods/plan/make.h"
#include "methods/plan/parse.h"

namespace methods::plan {

// One skill call of the plan.
struct SkillCall {
  int skill_index = -1;  // index into the skill library
  std::string skill;     // the library entry, e.g. "put can on/in X"
  std::string argument;  // what X names, e.g. "bin 1"; empty for skills without X
  std::string text;      // the item as the answer wrote it
};

enum class SkillDropReason {
  kNotInLibrary,     // the item matches no skill of the library
  kMissingArgument,  // a skill with X, but nothing where X goes
};
std::string AsString(SkillDropReason reason);

struct DroppedSkill {
  std::string text;
  SkillDropReason reason = SkillDropReason::kNotInLibrary;
};

struct SkillPlan {
  ParseStatus status = ParseStatus::kNoSteps;  // kOk when at least one call survived
  std::vector<SkillCall> calls;
  std::vector<DroppedSkill> dropped;
};

// Parses a SayCan answer against a skill library.
SkillPlan ParseSkillPlan(const std::string& answer, const std::vector<std::string>& library);

// SayCan's planning call: the App. E.4 prompt with the task suite's skill library, the backend, the parse.
struct SkillPlanResult {
  PlanStatus status = PlanStatus::kOk;  // kOk, kNoDescription, kLlmFailed, kNoSteps or kEmptyPlan
  std::string error;                    // why, when status is not kOk
  std::string prompt;                   // the prompt sent
  llm::Completion completion;           // the backend's answer
  SkillPlan plan;                       // calls and dropped items
  explicit operator bool() const { return status == PlanStatus::kOk; }
  // saycan.plan_ok, saycan.plan_calls, saycan.plan_dropped, saycan.llm_attempts.
  std::map<std::string, double> Metrics() const;
};

// Builds the SayCan prompt for the task (TaskInfo::suite picks the skill library; throws std::logic_error for
// a suite without one), asks the backend and parses the answer against the library.
SkillPlanResult MakeSkillPlan(const envs::TaskInfo& task, const PlanConfig& config, llm::Backend& backend);

}  // namespace methods::plan

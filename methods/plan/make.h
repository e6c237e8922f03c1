// The Plan module (paper Sec. 3.3, App. D.1): task description -> PSL prompt -> LLM backend -> parse ->
// hallucination filter -> grounded plan. Expected failures come back as a PlanStatus with an error text;
// the method decides what a failed plan means for its cell.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "envs/env.h"
#include "harness/api/params.h"
#include "methods/llm/backend.h"
#include "methods/llm/prompt_library.h"
#include "methods/plan/filter.h"
#include "methods/plan/parse.h"

namespace methods::plan {

struct PlanConfig {
  std::string model = "gpt-4";                   // llm.model
  double temperature = 0;                        // llm.temperature (paper: 0, "for determinism")
  std::string system = "You are a helpful assistant.";  // system message of the official dev code (llm_utils.py)
  std::string prompts_dir;                       // prompts folder; "" = prompts/ of the source tree
};

// PlanConfig from a cell's llm.* parameters (llm::LlmParamTable()).
PlanConfig PlanConfigFromParams(const harness::ParamSet& params);

enum class PlanStatus {
  kOk,             // at least one grounded step
  kNoDescription,  // the task has no description and App. G does not list it
  kLlmFailed,      // the backend returned no answer (not recorded, HTTP failure, ...): see error
  kNoSteps,        // the answer holds nothing that parses as a (region, condition) pair
  kEmptyPlan,      // every parsed step was dropped as a hallucination (see dropped)
};
std::string AsString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kOk;
  std::string error;                       // why, when status is not kOk
  std::string prompt;                      // the prompt sent
  llm::Completion completion;              // the backend's answer (text, status, attempts)
  ParsedPlan parsed;                       // every step the answer held
  std::vector<envs::PlanStep> steps;       // the plan: kept steps, condition canonical
  std::vector<GroundedStep> grounded;      // the same steps with their grounding
  std::vector<DroppedStep> dropped;        // hallucinated steps and why
  explicit operator bool() const { return status == PlanStatus::kOk; }
  // Numbers for the cell's metrics table: plan.steps, plan.parsed_steps, plan.dropped,
  // plan.dropped.<reason> for every DropReason, plan.llm_attempts, plan.ok.
  std::map<std::string, double> Metrics() const;
};

// The task's description: TaskInfo::description, else App. G's (prompts/tasks.yaml), else "".
std::string TaskDescription(const envs::TaskInfo& task, const llm::PromptLibrary& library);

// Builds the prompt from the task description (TaskInfo::description; App. G's when that is empty), asks
// the backend, parses, filters and grounds. Throws only for a broken prompts/ folder.
PlanResult MakePlan(const envs::TaskInfo& task, const PlanConfig& config, llm::Backend& backend);

// The same after the LLM call: parse, filter and ground one answer.
PlanResult PlanFromAnswer(const envs::TaskInfo& task, const std::string& answer, const SynonymTable& synonyms);

}  // namespace methods::plan

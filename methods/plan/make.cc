#include "methods/plan/make.h"

#include <fmt/format.h>

#include "methods/llm/llm_config.h"

namespace methods::plan {

std::string AsString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kNoDescription: return "no_description";
    case PlanStatus::kLlmFailed: return "llm_failed";
    case PlanStatus::kNoSteps: return "no_steps";
    case PlanStatus::kEmptyPlan: return "empty_plan";
  }
  return "unknown";
}

PlanConfig PlanConfigFromParams(const harness::ParamSet& params) {
  const llm::LlmConfig llm = llm::LlmConfigFromParams(params);
  PlanConfig c;
  c.model = llm.model;
  c.temperature = llm.temperature;
  return c;
}

std::map<std::string, double> PlanResult::Metrics() const {
  std::map<std::string, double> m = {
      {"plan.ok", status == PlanStatus::kOk ? 1.0 : 0.0},
      {"plan.steps", static_cast<double>(steps.size())},
      {"plan.parsed_steps", static_cast<double>(parsed.steps.size())},
      {"plan.dropped", static_cast<double>(dropped.size())},
      {"plan.llm_attempts", static_cast<double>(completion.attempts)},
  };
  for (DropReason r : {DropReason::kUnknownCondition, DropReason::kNoMatch, DropReason::kAmbiguousRegion,
                       DropReason::kEmptyRegion}) {
    m["plan.dropped." + AsString(r)] = 0;
  }
  for (const auto& d : dropped) m["plan.dropped." + AsString(d.reason)] += 1;
  return m;
}

PlanResult PlanFromAnswer(const envs::TaskInfo& task, const std::string& answer, const SynonymTable& synonyms) {
  PlanResult result;
  result.completion.text = answer;
  // Parse what the LLM wrote.
  result.parsed = ParsePlan(answer);
  if (result.parsed.status != ParseStatus::kOk) {
    result.status = PlanStatus::kNoSteps;
    result.error = fmt::format("the LLM answer for {} holds no (region, condition) step ({}): {}", task.name,
                               AsString(result.parsed.status), answer.substr(0, 300));
    return result;
  }
  // Drop hallucinated steps and ground the rest.
  FilteredPlan filtered = FilterPlan(task, result.parsed.steps, synonyms);
  result.dropped = std::move(filtered.dropped);
  result.grounded = std::move(filtered.kept);
  for (const auto& g : result.grounded) result.steps.push_back(g.step);
  if (result.steps.empty()) {
    result.status = PlanStatus::kEmptyPlan;
    std::string why;
    for (const auto& d : result.dropped) why += fmt::format("{}[{}] {}", why.empty() ? "" : "; ", AsString(d.reason), d.detail);
    result.error = fmt::format("every step of the plan for {} was dropped as a hallucination: {}", task.name, why);
  }
  return result;
}

std::string TaskDescription(const envs::TaskInfo& task, const llm::PromptLibrary& library) {
  if (!task.description.empty()) return task.description;
  const llm::PaperTask* paper = library.FindTask(task.name);
  return paper == nullptr ? "" : paper->description;
}

PlanResult MakePlan(const envs::TaskInfo& task, const PlanConfig& config, llm::Backend& backend) {
  const llm::PromptLibrary library(config.prompts_dir.empty() ? llm::DefaultPromptsDir()
                                                              : std::filesystem::path(config.prompts_dir));
  // The task description: the env's own, else App. G's.
  const std::string description = TaskDescription(task, library);
  if (description.empty()) {
    PlanResult result;
    result.status = PlanStatus::kNoDescription;
    result.error = fmt::format("task {} has no description (TaskInfo::description is empty and {} does not list it)",
                               task.name, (library.dir() / "tasks.yaml").string());
    return result;
  }
  // Ask the LLM.
  llm::CompletionRequest request;
  request.model = config.model;
  request.temperature = config.temperature;
  request.system = config.system;
  request.prompt = library.PslPrompt(description);
  llm::Completion completion = backend.Complete(request);
  if (!completion) {
    PlanResult result;
    result.status = PlanStatus::kLlmFailed;
    result.prompt = request.prompt;
    result.error = fmt::format("LLM plan for {} failed ({}): {}", task.name, llm::AsString(completion.status),
                               completion.error);
    result.completion = std::move(completion);
    return result;
  }
  // Parse, filter, ground.
  PlanResult result = PlanFromAnswer(task, completion.text, library.synonyms());
  result.prompt = request.prompt;
  result.completion = std::move(completion);
  return result;
}

}  // namespace methods::plan

#include "methods/plan/skills.h"

#include <fmt/format.h>

#include <cctype>
#include <regex>
#include <sstream>

namespace methods::plan {
namespace {

// Lower-case words without articles or punctuation (a '/' stays, for "on/in").
std::vector<std::string> Words(const std::string& text) {
  std::string plain;
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    plain += (std::isalnum(u) || c == '/') ? static_cast<char>(std::tolower(u)) : ' ';
  }
  std::vector<std::string> words;
  std::istringstream in(plain);
  for (std::string w; in >> w;) {
    if (w != "the" && w != "a" && w != "an") words.push_back(w);
  }
  return words;
}

std::string Join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// A library skill as a regex over Words(): "on/in" accepts on, in, into, onto, inside; "x" captures the rest.
std::regex SkillPattern(const std::string& skill, bool* has_argument) {
  std::string pattern;
  *has_argument = false;
  for (const auto& w : Words(skill)) {
    if (!pattern.empty()) pattern += " ";
    if (w == "on/in") {
      pattern += "(?:on/in|on|in|into|onto|inside)";
    } else if (w == "x") {
      pattern += "(.+)";
      *has_argument = true;
    } else {
      pattern += w;  // words are [a-z0-9/] only: nothing to escape
    }
  }
  return std::regex(pattern);
}

}  // namespace

std::string AsString(SkillDropReason reason) {
  switch (reason) {
    case SkillDropReason::kNotInLibrary: return "not_in_library";
    case SkillDropReason::kMissingArgument: return "missing_argument";
  }
  return "unknown";
}

SkillPlan ParseSkillPlan(const std::string& answer, const std::vector<std::string>& library) {
  SkillPlan plan;
  const std::vector<std::string> items = ParseItemList(answer);
  if (items.empty()) {
    plan.status = answer.find_first_not_of(" \t\r\n") == std::string::npos ? ParseStatus::kEmptyAnswer
                                                                              : ParseStatus::kNoSteps;
    return plan;
  }
  for (const auto& item : items) {
    const std::string words = Join(Words(item));
    bool matched = false, wanted_argument = false;
    for (int i = 0; i < static_cast<int>(library.size()) && !matched; ++i) {
      bool has_argument = false;
      std::smatch m;
      const std::regex pattern = SkillPattern(library[i], &has_argument);
      if (std::regex_match(words, m, pattern)) {
        plan.calls.push_back({i, library[i], has_argument ? m[1].str() : "", item});
        matched = true;
      } else if (has_argument && words == Join(Words(library[i].substr(0, library[i].rfind(" X"))))) {
        wanted_argument = true;  // "put can on/in" with nothing after it
      }
    }
    if (!matched) {
      plan.dropped.push_back({item, wanted_argument ? SkillDropReason::kMissingArgument : SkillDropReason::kNotInLibrary});
    }
  }
  plan.status = plan.calls.empty() ? ParseStatus::kNoSteps : ParseStatus::kOk;
  return plan;
}

std::map<std::string, double> SkillPlanResult::Metrics() const {
  return {{"saycan.plan_ok", status == PlanStatus::kOk ? 1.0 : 0.0},
          {"saycan.plan_calls", static_cast<double>(plan.calls.size())},
          {"saycan.plan_dropped", static_cast<double>(plan.dropped.size())},
          {"saycan.llm_attempts", static_cast<double>(completion.attempts)}};
}

SkillPlanResult MakeSkillPlan(const envs::TaskInfo& task, const PlanConfig& config, llm::Backend& backend) {
  const llm::PromptLibrary library(config.prompts_dir.empty() ? llm::DefaultPromptsDir()
                                                              : std::filesystem::path(config.prompts_dir));
  SkillPlanResult result;
  const std::vector<std::string>& skills = library.SkillLibrary(task.suite);
  const std::string description = TaskDescription(task, library);
  if (description.empty()) {
    result.status = PlanStatus::kNoDescription;
    result.error = fmt::format("task {} has no description", task.name);
    return result;
  }
  // Ask the LLM with the suite's skill library.
  llm::CompletionRequest request{config.model, config.temperature, config.system,
                                 library.SayCanPrompt(task.suite, description), 0};
  result.prompt = request.prompt;
  result.completion = backend.Complete(request);
  if (!result.completion) {
    result.status = PlanStatus::kLlmFailed;
    result.error = fmt::format("SayCan plan for {} failed ({}): {}", task.name,
                               llm::AsString(result.completion.status), result.completion.error);
    return result;
  }
  // Match the answer's items to the library.
  result.plan = ParseSkillPlan(result.completion.text, skills);
  if (result.plan.calls.empty()) {
    result.status = result.plan.dropped.empty() ? PlanStatus::kNoSteps : PlanStatus::kEmptyPlan;
    result.error = fmt::format("the SayCan answer for {} names no skill of the {} library: {}", task.name, task.suite,
                               result.completion.text.substr(0, 300));
  }
  return result;
}

}  // namespace methods::plan

#include "methods/saycan/saycan_plan.h"

#include <fmt/format.h>

#include "methods/llm/llm_config.h"
#include "methods/llm/prompt_library.h"
#include "methods/plan/make.h"

namespace methods::saycan {

std::string AsString(PlanFailure failure) {
  switch (failure) {
    case PlanFailure::kNone: return "none";
    case PlanFailure::kNoPlan: return "no_plan";
    case PlanFailure::kGrounding: return "grounding";
  }
  return "unknown";
}

namespace {

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::optional<SkillStage> StageOfSkill(const plan::SkillCall& call) {
  const std::string& skill = call.skill;
  // robosuite's "pick X" / "put X on/in Y"; Meta-World's "grasp X" / "place X on/in Y" (App. E.4 libraries).
  if (StartsWith(skill, "pick ")) return SkillStage{skill.substr(5), seq::Condition::kGrasp};
  if (StartsWith(skill, "grasp ") && skill.find("door") == std::string::npos)
    return SkillStage{skill.substr(6), seq::Condition::kGrasp};
  if ((StartsWith(skill, "put ") || StartsWith(skill, "place ")) && !call.argument.empty())
    return SkillStage{call.argument, seq::Condition::kPlace};
  // Meta-World's "hit nail with hammer": push the nail with the held tool.
  if (StartsWith(skill, "hit ") && skill.find(" with ") != std::string::npos)
    return SkillStage{skill.substr(4, skill.find(" with ") - 4), seq::Condition::kPush};
  return std::nullopt;
}

SayCanPlan GroundSkillCalls(const envs::TaskInfo& task, const std::vector<plan::SkillCall>& calls,
                            const plan::SynonymTable& synonyms) {
  SayCanPlan plan;
  plan.calls = calls;
  const plan::Grounder grounder(task, synonyms);
  for (const plan::SkillCall& call : calls) {
    const std::optional<SkillStage> stage = StageOfSkill(call);
    if (!stage) {
      plan.failure = PlanFailure::kGrounding;
      plan.error = fmt::format("{}: skill '{}' has no SayCan primitive (only pick / grasp, put / place and hit are "
                               "scripted)", task.name, call.skill);
      plan.steps.clear();
      return plan;
    }
    const plan::Grounding g = grounder.Ground(stage->label);
    if (!g) {
      plan.failure = PlanFailure::kGrounding;
      plan.error = fmt::format("{}: '{}' (from '{}') does not ground: {}", task.name, stage->label, call.text,
                               plan::AsString(g.status));
      plan.steps.clear();
      return plan;
    }
    seq::SeqStep s;
    s.condition = stage->condition;
    s.object = g.target.object_index;
    s.region = g.target.region_index;
    s.label = stage->label;
    if (s.object < 0 && s.region >= 0) s.object = task.regions[s.region].object_index;
    // A pick needs a movable object; a put needs a region to land in.
    if (s.condition == seq::Condition::kGrasp && (s.object < 0 || !task.objects[s.object].movable)) {
      plan.failure = PlanFailure::kGrounding;
      plan.error = fmt::format("{}: pick target '{}' is not a movable object", task.name, stage->label);
      plan.steps.clear();
      return plan;
    }
    if ((s.condition == seq::Condition::kPlace || s.condition == seq::Condition::kPush) && s.region < 0) {
      plan.failure = PlanFailure::kGrounding;
      plan.error = fmt::format("{}: {} target '{}' is not a region (bin, peg, nail)", task.name, call.skill,
                               stage->label);
      plan.steps.clear();
      return plan;
    }
    plan.steps.push_back(s);
  }
  if (plan.steps.empty()) {
    plan.failure = PlanFailure::kGrounding;
    plan.error = fmt::format("{}: the plan has no skill calls", task.name);
  }
  return plan;
}

SayCanPlan MakeSayCanPlan(const envs::TaskInfo& task, const harness::ParamSet& params) {
  const plan::PlanConfig config = plan::PlanConfigFromParams(params);
  const std::unique_ptr<llm::Backend> backend = llm::MakeBackend(llm::LlmConfigFromParams(params));
  const plan::SkillPlanResult result = plan::MakeSkillPlan(task, config, *backend);
  SayCanPlan plan;
  if (!result) {
    plan.failure = PlanFailure::kNoPlan;
    plan.error = result.error;
  } else {
    const llm::PromptLibrary library(config.prompts_dir.empty() ? llm::DefaultPromptsDir()
                                                                : std::filesystem::path(config.prompts_dir));
    plan = GroundSkillCalls(task, result.plan.calls, library.synonyms());
  }
  plan.metrics = result.Metrics();
  plan.metrics["saycan.plan_grounded"] = plan ? 1.0 : 0.0;
  return plan;
}

}  // namespace methods::saycan

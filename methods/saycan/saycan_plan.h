// SayCan's plan as Sequencer stages: the App. E.4 answer (plan::MakeSkillPlan: prompt with the suite's skill
// library -> llm.* backend -> items matched to library skills) turned into grounded SeqSteps. "pick X" is a
// grasp stage on object X, "put Y on/in X" a place stage on region/object X (Meta-World's library: "grasp X",
// "place Y on/in X", "hit X with Y" a push stage on X); labels are grounded with the
// Plan module's Grounder (exact, normalized, synonyms, token overlap). Skills without a scripted primitive
// (the door skills) and labels that ground to nothing make the plan fail with kGrounding, never an exception.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "envs/env.h"
#include "harness/api/params.h"
#include "methods/plan/ground.h"
#include "methods/plan/skills.h"
#include "methods/seq/sequencer.h"

namespace methods::saycan {

enum class PlanFailure {
  kNone,       // every call became a grounded stage
  kNoPlan,     // the LLM gave no usable skill list (plan::SkillPlanResult not ok)
  kGrounding,  // a call names a skill without a primitive, or a label that grounds to nothing / ambiguously
};
// "none", "no_plan", "grounding" (the fail.<reason> names).
std::string AsString(PlanFailure failure);

// What one library skill asks the Sequencer for: the label to ground and the stage's condition.
struct SkillStage {
  std::string label;
  seq::Condition condition = seq::Condition::kGrasp;
};
// "pick <object>" / "grasp <object>" -> (object, grasp); "put <held> on/in X" / "place <held> on/in X" -> (X,
// place); "hit <X> with <tool>" -> (X, push, with the held tool). Other skills (grasp/turn door handle, "lift
// wrench", "place hammer" without a target, the kitchen skills) have no SayCan primitive here: nullopt.
std::optional<SkillStage> StageOfSkill(const plan::SkillCall& call);

struct SayCanPlan {
  PlanFailure failure = PlanFailure::kNone;
  std::string error;                  // why, when failure != kNone
  std::vector<seq::SeqStep> steps;    // one per skill call (kNone only)
  std::vector<plan::SkillCall> calls;  // the calls the steps came from
  // saycan.plan_ok, saycan.plan_calls, saycan.plan_dropped, saycan.llm_attempts, saycan.plan_grounded.
  std::map<std::string, double> metrics;
  explicit operator bool() const { return failure == PlanFailure::kNone; }
};

// Grounds parsed skill calls against the task's scene.
SayCanPlan GroundSkillCalls(const envs::TaskInfo& task, const std::vector<plan::SkillCall>& calls,
                            const plan::SynonymTable& synonyms);

// The whole planning step for a cell: llm.* backend, MakeSkillPlan, GroundSkillCalls.
SayCanPlan MakeSayCanPlan(const envs::TaskInfo& task, const harness::ParamSet& params);

}  // namespace methods::saycan

#include "methods/plan/filter.h"

#include <fmt/format.h>

namespace methods::plan {
namespace {

std::string CandidateNames(const std::vector<GroundTarget>& candidates) {
  std::string names;
  for (const auto& c : candidates) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

}  // namespace

std::string AsString(DropReason reason) {
  switch (reason) {
    case DropReason::kUnknownCondition: return "unknown_condition";
    case DropReason::kNoMatch: return "no_match";
    case DropReason::kAmbiguousRegion: return "ambiguous_region";
    case DropReason::kEmptyRegion: return "empty_region";
  }
  return "unknown";
}

FilteredPlan FilterPlan(const envs::TaskInfo& task, const std::vector<ParsedStep>& steps, const SynonymTable& synonyms) {
  FilteredPlan out;
  const Grounder grounder(task, synonyms);
  for (size_t index = 0; index < steps.size(); ++index) {
    const ParsedStep& step = steps[index];
    const auto condition = CanonicalCondition(step.condition);
    if (!condition) {
      out.dropped.push_back({step, index, DropReason::kUnknownCondition,
                             fmt::format("condition '{}' is not one of grasp, place, push, open, close, turn",
                                         step.condition)});
      continue;
    }
    const Grounding g = grounder.Ground(step.region);
    switch (g.status) {
      case GroundStatus::kGrounded:
        out.kept.push_back({envs::PlanStep{step.region, *condition}, g});
        break;
      case GroundStatus::kAmbiguous:
        out.dropped.push_back({step, index, DropReason::kAmbiguousRegion,
                               fmt::format("region '{}' matches several targets of {} ({} match): {}", step.region,
                                           task.name, AsString(g.match), CandidateNames(g.candidates))});
        break;
      case GroundStatus::kNoMatch:
        out.dropped.push_back({step, index, DropReason::kNoMatch,
                               fmt::format("region '{}' names no object or region of {} (the scene has {})",
                                           step.region, task.name, SceneTargets(task))});
        break;
      case GroundStatus::kEmptyLabel:
        out.dropped.push_back({step, index, DropReason::kEmptyRegion, "the step has no region"});
        break;
    }
  }
  return out;
}

}  // namespace methods::plan

// The hallucination filter of App. D.1: "we delete components of the plan that contain such hallucinations".
// A step is dropped when its condition is not one of grasp, place, push, open, close, turn, or when its region
// grounds to no object or region of the scene (or to several: ambiguity is reported, not guessed).
// What was dropped is kept, with the reason, so the method can store it as cell metrics.
#pragma once

#include <string>
#include <vector>

#include "envs/env.h"
#include "methods/plan/ground.h"
#include "methods/plan/parse.h"

namespace methods::plan {

enum class DropReason {
  kUnknownCondition,  // the condition is not one of the six (e.g. "pick", "lift")
  kNoMatch,           // the region names nothing in the scene (e.g. "bin 5", "blue plate")
  kAmbiguousRegion,   // the region names several scene targets equally well (e.g. "nut" with two nuts)
  kEmptyRegion,       // no region text at all
};
std::string AsString(DropReason reason);

// A step the filter removed.
struct DroppedStep {
  ParsedStep step;
  size_t index = 0;  // the step's position in the parsed plan, from 0
  DropReason reason = DropReason::kUnknownCondition;
  std::string detail;  // e.g. "condition 'pick' is not one of grasp, place, push, open, close, turn"
};

// A step that survived, grounded to the scene.
struct GroundedStep {
  envs::PlanStep step;  // region as the answer wrote it, condition canonical (grasp | place | ...)
  Grounding grounding;  // kGrounded
};

struct FilteredPlan {
  std::vector<GroundedStep> kept;    // in plan order
  std::vector<DroppedStep> dropped;  // in plan order
};

// Filters parsed steps against the task's scene.
FilteredPlan FilterPlan(const envs::TaskInfo& task, const std::vector<ParsedStep>& steps, const SynonymTable& synonyms);

}  // namespace methods::plan

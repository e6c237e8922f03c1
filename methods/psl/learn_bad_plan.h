// The bad-plans ablation (paper App. C, Fig. C.4): PSL trained with an incorrect high-level plan. A corruption
// rewrites a grounded plan, deterministically, into a plan the Sequencer still runs but that is wrong. The paper
// does not say how its wrong plans were made; these three are ours (methods/psl/README.md, "Bad plans"):
//   swap_stages   the first two stages trade places: [grasp wrench, place peg] -> [place peg, grasp wrench]
//   wrong_object  the first stage that is not a place aims at another object of the scene: the first other movable
//                 object in TaskInfo order, else the first other object: [grasp wrench, place peg] -> [grasp peg,
//                 place peg]
//   drop_stage    the first stage is left out: [grasp wrench, place peg] -> [place peg]
// Each keeps the plan non-empty; a plan it cannot apply to (swap or drop on a one-stage plan, a scene with one
// object) is an error that names why.
#pragma once

#include <string>
#include <vector>

#include "envs/env.h"
#include "methods/psl/learn_config.h"
#include "methods/seq/sequencer.h"

namespace methods::psl {

enum class PlanCorruption { kNone, kSwapStages, kWrongObject, kDropStage };

// The corruption a psl.plan value asks for (kNone for llm and task).
PlanCorruption CorruptionOf(PlanChoice choice);

struct CorruptedPlan {
  std::vector<seq::SeqStep> steps;  // the wrong plan (the input unchanged for kNone)
  std::string error;                // why the corruption cannot apply to this plan, or ""
  bool ok() const { return error.empty(); }
};

// `plan` grounded against `task`. Never throws for a plan it cannot corrupt: that is `error`.
CorruptedPlan CorruptPlan(const envs::TaskInfo& task, std::vector<seq::SeqStep> plan, PlanCorruption corruption);

// "grasp 'green wrench' (wrench), place 'maroon peg' (peg region)": each stage's condition, label and target, for
// logs and messages.
std::string DescribePlan(const envs::TaskInfo& task, const std::vector<seq::SeqStep>& plan);

}  // namespace methods::psl

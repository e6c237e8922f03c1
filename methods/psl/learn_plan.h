// The plan the `psl` method follows (psl.plan): `llm` runs the Plan module (prompt -> llm.* backend, the
// recorded answers by default -> parse -> hallucination filter -> grounding); `task` takes the paper's plan
// stored with the task (TaskInfo::plan) and grounds it by exact label; `swap_stages`, `wrong_object` and
// `drop_stage` take the Plan module's plan and make it wrong (learn_bad_plan.h, the ablation of Fig. C.4).
//
// A recorded answer (llm.backend=recorded) is an input file: a step naming something the scene lacks is an error
// naming the file, the stage, the label and what the scene has, known when the grid loads (CheckPslCell). A live
// answer (llm.backend=openai) is known only when the cell runs; its hallucinated steps are dropped, as the paper's
// filter does (App. D.1), and a plan left empty fails the cell with the reasons.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "envs/env.h"
#include "harness/api/params.h"
#include "methods/method.h"
#include "methods/psl/learn_config.h"
#include "methods/seq/sequencer.h"

namespace methods::psl {

struct LearnPlan {
  std::vector<seq::SeqStep> steps;        // what the Sequencer follows (after psl.plan's corruption, if any)
  std::map<std::string, double> metrics;  // plan.* from the Plan module (llm sources), psl.plan_stages,
                                          // psl.plan_corrupted (1 for a bad plan)
  std::string source;                     // where the plan came from, e.g. "recorded answer prompts/recorded/..."
  std::string error;                      // why there is no plan to follow, or ""
  std::string error_key;                  // the parameter at fault: psl.plan, or llm.store for a recorded answer
  bool ok() const { return error.empty(); }
};

// `params` gives the Plan module its llm.* keys. Expected failures come back in `error` (naming the task, the
// plan's source and the stage), never thrown.
LearnPlan ResolvePlan(const envs::TaskInfo& task, PlanChoice choice, const harness::ParamSet& params);

// The same; throws std::runtime_error with the error.
LearnPlan PlanForLearning(const envs::TaskInfo& task, PlanChoice choice, const harness::ParamSet& params);

// MethodInfo::check_cell of `psl`: the plan of a cell whose plan is known before it runs (psl.plan=task, or a
// recorded answer) must exist, ground fully and take its corruption; a live answer is checked when the cell runs.
// Builds each task once per process (its TaskInfo is cached).
std::optional<ParamProblem> CheckPslCell(const std::string& task, const harness::ParamSet& params);

}  // namespace methods::psl

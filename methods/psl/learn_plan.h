// The plan the `psl` method follows (psl.plan): `llm` runs the Plan module (prompt -> llm.* backend, the
// recorded answers by default -> parse -> hallucination filter -> grounding); `task` takes the paper's plan
// stored with the task (TaskInfo::plan) and grounds it by exact label.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "envs/env.h"
#include "harness/api/params.h"
#include "methods/psl/learn_config.h"
#include "methods/seq/sequencer.h"

namespace methods::psl {

struct LearnPlan {
  std::vector<seq::SeqStep> steps;
  std::map<std::string, double> metrics;  // plan.* numbers from the Plan module (empty for `task`)
};

// `params` gives the Plan module its llm.* and plan keys (PlanSource::kLlm). Throws std::runtime_error naming the
// task and the Plan module's status when no usable plan comes back.
LearnPlan PlanForLearning(const envs::TaskInfo& task, PlanSource source, const harness::ParamSet& params);

}  // namespace methods::psl

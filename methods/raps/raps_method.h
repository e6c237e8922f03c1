// The `raps` baseline (paper Sec. 4.2, "RAPS"; Dalal et al. 2021): RL over a library of parameterized action
// primitives, one agent step per primitive. Learner: DrQ-v2 (methods/rl) over the flat [scores | args] action with
// RAPS's exploration; the paper's numbers come from DreamerV2 (raps.learner). See methods/raps/README.md.
#pragma once

#include <optional>
#include <string>

#include "methods/method.h"

namespace methods {

MethodInfo RapsMethod();

namespace raps {
// The grid-load check of a raps cell: the task's suite has a library and raps.primitives fits it.
std::optional<ParamProblem> CheckRapsCell(const std::string& task, const harness::ParamSet& params);
}  // namespace raps

}  // namespace methods

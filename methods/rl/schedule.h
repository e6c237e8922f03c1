// Exploration-noise schedules as DrQ-v2 writes them: "0.2" (constant), "linear(init,final,duration)" and
// "step_linear(init,final1,duration1,final2,duration2)", counted in agent steps (methods/rl/README.md). A duration
// may also be a share of the cell's planned agent steps, "linear(1.0,0.1,50%)": the schedule then fits any task
// horizon and budget (an RS-Lift episode has half the agent steps of an RS-Can one).
#pragma once

#include <cstdint>
#include <string>

namespace methods::rl {

struct Schedule {
  double init = 1.0;       // value at step 0
  double final1 = 1.0;     // value after duration1 steps
  int64_t duration1 = 0;   // 0: constant init
  double final2 = 1.0;     // step_linear only: value after a further duration2 steps
  int64_t duration2 = 0;   // 0: no second segment
  // Value at `step` agent steps.
  double At(int64_t step) const;
};

// Parses a schedule string; `planned_steps` (agent steps the whole training will take) resolves '%' durations,
// 0 when unknown. Throws std::invalid_argument quoting the text and the accepted forms, or for a '%' duration
// without planned steps.
Schedule ParseSchedule(const std::string& text, int64_t planned_steps = 0);

}  // namespace methods::rl

// A fixture schema (methods with realistic parameters, task names) and budgets, so grid tests do not depend
// on what the real registries hold while the other modules are being written.
#pragma once

#include <string>

#include "harness/grid/budgets.h"
#include "harness/grid/grid.h"

namespace grid_test {

// psl (seq.pose_noise_sigma float [0,1], psl.obs choices, psl.stage_termination choices, rl.batch_size int,
// psl.use_llm bool, psl.late float [0,1] default 0.5 added later), e2e (rl.batch_size, e2e.action_repeat), saycan
// (seq.pose_noise_sigma), random.
const harness::GridSchema& Schema();
// Presets smoke, quick and paper with small distinct numbers.
const harness::BudgetPresets& Budgets();
// Loads `yaml` as the grid file "exp/test.yaml" against the fixtures.
harness::Grid Load(const std::string& yaml, const std::optional<std::string>& budget_override = std::nullopt);

}  // namespace grid_test

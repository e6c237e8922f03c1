// The `e2e` baseline (paper Sec. 4.2, "E2E: DrQ-v2"): one DrQ-v2 agent over the whole task from the global
// view, the env's own reward, trained for budget.train_episodes episodes with the shared evaluation protocol.
// Parameters: e2e.obs, e2e.action_repeat, e2e.horizon, and every rl.* key. See methods/e2e/README.md.
#pragma once

#include "methods/method.h"

namespace methods {

MethodInfo E2EMethod();

}  // namespace methods

// The `random` method: uniform random actions in [-1, 1]^action_dim, drawn from a generator seeded by the
// episode seed. It "trains" for budget.train_episodes episodes (recorded, nothing is learned) and evaluates with
// the shared protocol at every eval point, so its curve is the floor every learner should beat. It also
// exercises the harness end to end: checkpoints (counters only), resume, stop requests, and on-purpose
// failures (random.debug_* parameters, for crash-isolation tests; see methods/random/README.md).
#pragma once

#include "methods/method.h"

namespace methods {

MethodInfo RandomMethod();

}  // namespace methods

// The `random` method: uniform random actions in [-1, 1]^action_dim, drawn from a generator seeded by the
// episode seed. It "trains" for budget.train_episodes episodes (recorded, nothing is learned) and evaluates with
// the shared protocol at every eval point, so its curve is the floor every learner should beat. It also
// exercises the harness end to end: checkpoints (counters only), resume, stop requests, and on-purpose
// failures (random.debug_* parameters, for crash-isolation tests; see methods/random/README.md).
#pragma once

#include <cstdint>

#include "harness/api/param_table.h"
#include "methods/method.h"

namespace methods {

// How a cell dies on purpose (testing only): not at all, abort(), SIGSEGV, an exception, _Exit(7), or a hang
// that ignores stop requests.
enum class DebugFail { kNone, kAbort, kSegfault, kThrow, kExit, kHang };
inline constexpr harness::EnumName<DebugFail> kDebugFailNames[] = {
    {DebugFail::kNone, "none"},   {DebugFail::kAbort, "abort"}, {DebugFail::kSegfault, "segfault"},
    {DebugFail::kThrow, "throw"}, {DebugFail::kExit, "exit"},   {DebugFail::kHang, "hang"}};

// The `random.*` parameters; all are testing aids.
struct RandomConfig {
  DebugFail debug_fail = DebugFail::kNone;
  int64_t debug_fail_at = 0;  // training-episode count at which debug_fail strikes
  double debug_sleep_s = 0;   // sleep after each training episode, s

  bool operator==(const RandomConfig&) const = default;
};

// The one declaration of every `random.*` key.
const harness::ParamTable<RandomConfig>& RandomParamTable();

MethodInfo RandomMethod();

}  // namespace methods

// One attempt of one cell inside a worker process, shared by the two ways a worker keeps its results: the local
// store (worker.cc) and a shard in a cluster results directory (shard_worker.cc). Internal to run/.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "harness/api/recorder.h"
#include "harness/store/cells.h"
#include "methods/method.h"

namespace harness {

// Set by SIGTERM/SIGINT once InstallStopHandlers ran; the Recorder's StopRequested reads it.
std::atomic<bool>& StopFlag();
void InstallStopHandlers();

// The method's view of the cell of `row`, built from its stored config (throws std::invalid_argument for a config
// this build cannot read, e.g. an unknown method); `method` (optional) receives the cell's method.
methods::CellContext ContextForCell(const CellRow& row, const methods::MethodInfo** method = nullptr);

// How an attempt ended: the worker exit code (worker.h) and the status and error to store.
struct AttemptOutcome {
  int code = 0;                // kWorkerDone | kWorkerFailed | kWorkerInterrupted
  std::string status;          // done | failed | interrupted
  std::string error;           // "" when done
  double wall_s = 0;           // this attempt's wall time, s
  double cpu_s = 0;            // this attempt's CPU time (the worker process, all threads), s
};

// Runs the cell of `row` with `recorder` (the method's view is built from the stored config), records
// worker.attempt_wall_s and worker.attempt_cpu_s at step `attempt`, and says how it ended: a throw fails it, a stop request (StopFlag)
// interrupts it, unless `timed_out` is set by then, which fails it as past its time limit.
AttemptOutcome RunAttempt(const CellRow& row, Recorder& recorder, int64_t attempt,
                          const std::atomic<bool>* timed_out = nullptr, double timeout_s = 0);

}  // namespace harness

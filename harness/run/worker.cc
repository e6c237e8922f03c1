#include "harness/run/worker.h"

#include <fmt/format.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "harness/grid/grid.h"
#include "harness/run/attempt.h"
#include "harness/store/cells.h"
#include "harness/store/sqlite_recorder.h"
#include "methods/method.h"

namespace harness {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

void OnStopSignal(int) { g_stop.store(true); }

// Keeps cells.heartbeat fresh from its own connection while the method runs, so "alive" means "the process
// exists", whatever the method is doing.
class HeartbeatThread {
 public:
  HeartbeatThread(const std::string& db_path, std::string cell_id, double every_s)
      : store_(Store::Open(db_path, false)), cell_id_(std::move(cell_id)), every_s_(every_s),
        thread_([this] { Loop(); }) {}
  ~HeartbeatThread() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  void Loop() {
    std::unique_lock<std::mutex> lock(mu_);
    while (!cv_.wait_for(lock, std::chrono::duration<double>(every_s_), [this] { return done_; })) {
      try {
        TouchHeartbeat(store_, cell_id_, getpid());
      } catch (const std::exception& e) {
        fmt::print(stderr, "worker: heartbeat failed: {}\n", e.what());
      }
    }
  }
  Store store_;
  std::string cell_id_;
  double every_s_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

std::string ResolveCellId(Store& store, const WorkerOptions& o) {
  if (!o.cell_id.empty()) return o.cell_id;
  std::optional<std::string> id = CellIdAt(store, o.experiment, o.index);
  if (!id) throw std::invalid_argument(fmt::format("experiment '{}' has no cell at index {}", o.experiment, o.index));
  return *id;
}

// Builds the method's view of the cell from the stored config and runs it.
void RunCell(const CellRow& row, Recorder& recorder) {
  const methods::MethodInfo* method = nullptr;
  const methods::CellContext ctx = ContextForCell(row, &method);
  method->make()->Run(ctx, recorder);
}

int RunClaimed(Store& store, const WorkerOptions& o, const CellRow& row, int64_t attempt) {
  HeartbeatThread heartbeat(o.db_path, row.id, o.heartbeat_every_s);
  SqliteRecorder recorder(&store, row.id, CheckpointDirFor(o.db_path, row.id), &g_stop);
  const AttemptOutcome out = RunAttempt(row, recorder, attempt);
  FinishCell(store, row.id, getpid(), out.status, out.error);
  return out.code;
}

}  // namespace

methods::CellContext ContextForCell(const CellRow& row, const methods::MethodInfo** method) {
  const Cell cell = CellFromConfig(nlohmann::json::parse(row.config), row.experiment);
  const methods::MethodInfo* info = methods::FindMethod(cell.method);
  if (!info) throw std::invalid_argument(fmt::format("unknown method '{}'", cell.method));
  if (method) *method = info;
  methods::CellContext ctx;
  ctx.task = cell.task;
  ctx.seed = cell.seed;
  ctx.params = cell.params;
  ctx.budget = cell.budget;
  ctx.make_env = envs::MakeEnvFactory(cell.task);
  return ctx;
}

std::atomic<bool>& StopFlag() { return g_stop; }

void InstallStopHandlers() {
  struct sigaction sa = {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

namespace {
// CPU seconds of this process, all threads: a worker runs one cell, so the difference is the attempt's CPU cost,
// which a shared machine's wall time does not show.
double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

AttemptOutcome RunAttempt(const CellRow& row, Recorder& recorder, int64_t attempt, const std::atomic<bool>* timed_out,
                          double timeout_s) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ProcessCpuSeconds();
  AttemptOutcome out;
  try {
    RunCell(row, recorder);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cpu_s = ProcessCpuSeconds() - cpu_start;
  recorder.Metric("worker.attempt_wall_s", attempt, out.wall_s);
  recorder.Metric("worker.attempt_cpu_s", attempt, out.cpu_s);
  if (!out.error.empty()) {
    fmt::print(stderr, "worker: cell {} failed: {}\n", row.id, out.error);
    out.status = "failed";
    out.code = kWorkerFailed;
  } else if (timed_out && timed_out->load()) {
    out.error = fmt::format("timed out after {} s (cell_timeout_s / --timeout), stopped at a checkpoint", timeout_s);
    fmt::print(stderr, "worker: cell {} {}\n", row.id, out.error);
    out.status = "failed";
    out.code = kWorkerFailed;
  } else if (g_stop.load()) {
    fmt::print(stderr, "worker: cell {} interrupted after {:.1f} s; it resumes from its checkpoint\n", row.id,
               out.wall_s);
    out.status = "interrupted";
    out.error = "stopped by a signal";
    out.code = kWorkerInterrupted;
  } else {
    fmt::print(stderr, "worker: cell {} done in {:.1f} s\n", row.id, out.wall_s);
    out.status = "done";
    out.code = kWorkerDone;
  }
  return out;
}

extern const char* const kBuildCodeVersion;  // generated at build time (harness/CMakeLists.txt)

std::string CodeVersion() { return kBuildCodeVersion; }

int RunWorker(const WorkerOptions& o) {
  InstallStopHandlers();
  if (!o.shard_dir.empty()) return RunShardWorker(o);
  Store store = Store::Open(o.db_path, false);
  store.RequireCurrentSchema();
  std::string id;
  try {
    id = ResolveCellId(store, o);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "worker: {}\n", e.what());
    return kWorkerUsage;
  }
  int64_t attempt = 0;
  switch (ClaimCell(store, id, CodeVersion(), o.stale_after_s, &attempt)) {
    case Claim::kMissing:
      fmt::print(stderr, "worker: no cell {} in {}\n", id, o.db_path);
      return kWorkerUsage;
    case Claim::kAlreadyDone:
      fmt::print(stderr, "worker: cell {} is already done\n", id);
      return kWorkerDone;
    case Claim::kBusy:
      fmt::print(stderr, "worker: cell {} is held by another live process; not running it twice\n", id);
      return kWorkerBusy;
    case Claim::kClaimed:
      break;
  }
  fmt::print(stderr, "worker: cell {} attempt {} pid {} code {}\n", id, attempt, getpid(), CodeVersion());
  // A first attempt starts from nothing: a checkpoint left by an older database at the same path (e.g. one
  // deleted and recreated) belongs to rows that no longer exist.
  if (attempt == 1) std::filesystem::remove_all(CheckpointDirFor(o.db_path, id));
  return RunClaimed(store, o, *LoadCell(store, id), attempt);
}

}  // namespace harness

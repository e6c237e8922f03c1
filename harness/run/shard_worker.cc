// The worker's shard mode (`psl-harness worker --shard-dir DIR --cell ID`, what a task of `run --backend slurm`
// runs): the cell comes from DIR/cells/ID.json, the results go to a fresh shard of this attempt, liveness to its
// .live file (store/shard.h). The main store is never opened, so the task may run on any node.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>

#include "harness/run/attempt.h"
#include "harness/run/worker.h"
#include "harness/store/shard.h"
#include "harness/store/sqlite_recorder.h"

namespace harness {
namespace {

std::string SlurmJobId() {
  const char* job = std::getenv("SLURM_JOB_ID");
  return job ? job : "";
}

// Rewrites the attempt's .live file every `every_s` with a fresh heartbeat, and sets `timed_out` and the stop
// flag once the attempt has run `timeout_s` (> 0), so the method checkpoints and returns.
class LiveThread {
 public:
  LiveThread(std::string path, LiveState live, double every_s, double timeout_s)
      : path_(std::move(path)), live_(std::move(live)), every_s_(every_s), timeout_s_(timeout_s),
        start_(std::chrono::steady_clock::now()), thread_([this] { Loop(); }) {}
  ~LiveThread() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  const std::atomic<bool>& timed_out() const { return timed_out_; }

 private:
  void Loop() {
    std::unique_lock<std::mutex> lock(mu_);
    const double tick = timeout_s_ > 0 ? std::min(every_s_, 1.0) : every_s_;
    double since_beat = 0;
    while (!cv_.wait_for(lock, std::chrono::duration<double>(tick), [this] { return done_; })) {
      const double ran = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if (timeout_s_ > 0 && ran > timeout_s_ && !timed_out_.exchange(true)) StopFlag().store(true);
      if ((since_beat += tick) < every_s_) continue;
      since_beat = 0;
      live_.heartbeat = NowSeconds();
      try {
        WriteLive(path_, live_);
      } catch (const std::exception& e) {
        fmt::print(stderr, "worker: heartbeat failed: {}\n", e.what());
      }
    }
  }
  std::string path_;
  LiveState live_;
  double every_s_, timeout_s_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<bool> timed_out_{false};
  std::mutex mu_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

// What the earlier attempts of the cell left, as this worker starts.
struct Prior {
  std::string block;            // "" to run, else why not (then `code` is the exit code)
  int code = kWorkerDone;
  std::string lost;             // "" or an earlier attempt whose shard cannot be read: the cell starts over
  bool first = true;            // no earlier attempt in this results directory
};

// The latest attempt decides whether to run: done (with a readable shard) means done; a live holder means busy,
// unless it is this very Slurm task before a requeue (Slurm never runs one job twice at once, so that process
// is gone). An earlier shard that cannot be read lost its rows, which the checkpoint counts as recorded: then
// the cell starts over from nothing.
Prior InspectPriorAttempts(const WorkerOptions& o) {
  Prior p;
  const std::vector<int64_t> attempts = ShardAttempts(o.shard_dir, o.cell_id);
  if (attempts.empty()) return p;
  p.first = false;
  const std::optional<LiveState> live = ReadLive(ShardLivePath(o.shard_dir, o.cell_id, attempts.back()));
  const bool same_task = live && !live->slurm_job.empty() && live->slurm_job == SlurmJobId();
  if (live && live->status == "running" && !same_task && LiveHolderAlive(*live, NowSeconds(), o.stale_after_s)) {
    p.code = kWorkerBusy;
    p.block = fmt::format("cell {} is held by a live process (attempt {}, {} pid {}); not running it twice",
                          o.cell_id, attempts.back(), live->host, live->pid);
    return p;
  }
  for (int64_t n : attempts) {
    const std::string path = ShardDbPath(o.shard_dir, o.cell_id, n);
    const std::optional<LiveState> l = ReadLive(ShardLivePath(o.shard_dir, o.cell_id, n));
    if (l && l->fresh_start) p.lost.clear();  // that attempt did not build on the ones before it
    const bool wrote_nothing = !std::filesystem::exists(path) && l && l->status == "running";
    std::string problem;
    const bool readable = wrote_nothing || ReadShardRow(path, o.cell_id, &problem).has_value();
    if (!readable) p.lost = fmt::format("attempt {}: {}: {}", n, path, problem);
    if (readable && n == attempts.back() && l && l->status == "done" && p.lost.empty()) {
      p.block = fmt::format("cell {} is already done (attempt {})", o.cell_id, n);
      return p;
    }
  }
  return p;
}

// The shard's one cells row, as the main store would hold it after ClaimCell.
void InsertShardRow(Store& shard, const Cell& cell, const std::string& experiment, int64_t attempt,
                    const LiveState& live) {
  WriteTxn txn(shard);
  Stmt q(shard.db(),
         "INSERT INTO cells(id, experiment, method, task, seed, config, status, attempts, host, pid, heartbeat, "
         "started_at, code_version) VALUES (?, ?, ?, ?, ?, ?, 'running', ?, ?, ?, ?, ?, ?)");
  q.Bind(1, cell.id).Bind(2, experiment).Bind(3, cell.method).Bind(4, cell.task).Bind(5, static_cast<int64_t>(cell.seed));
  q.Bind(6, cell.config.dump()).Bind(7, attempt).Bind(8, live.host).Bind(9, live.pid).Bind(10, live.heartbeat);
  q.Bind(11, live.started_at).Bind(12, CodeVersion()).Run();
  txn.Commit();
}

int RunShardAttempt(const WorkerOptions& o, const Cell& cell, const CellFile& file, const Prior& prior,
                    LiveState live) {
  const int64_t attempt = ClaimShardAttempt(o.shard_dir, cell.id, file.attempts_before, live);
  const std::string live_path = ShardLivePath(o.shard_dir, cell.id, attempt);
  fmt::print(stderr, "worker: cell {} attempt {} pid {} slurm job {} shard {} code {}\n", cell.id, attempt, live.pid,
             live.slurm_job.empty() ? "-" : live.slurm_job, ShardDbPath(o.shard_dir, cell.id, attempt), CodeVersion());
  if (!prior.lost.empty())
    fmt::print(stderr, "worker: rows of an earlier attempt are lost ({}): the cell starts over\n", prior.lost);
  // A first attempt starts from nothing: a checkpoint left from an older results directory at the same path
  // belongs to shards that no longer exist.
  live.fresh_start = prior.first || !prior.lost.empty();
  if (live.fresh_start) std::filesystem::remove_all(ShardCheckpointDir(o.shard_dir, cell.id));
  WriteLive(live_path, live);
  AttemptOutcome out;
  {
    Store shard = OpenShard(ShardDbPath(o.shard_dir, cell.id, attempt), true);
    InsertShardRow(shard, cell, file.experiment, attempt, live);
    const double timeout_s = o.timeout_s >= 0 ? o.timeout_s : cell.budget.cell_timeout_s;
    LiveThread beat(live_path, live, o.heartbeat_every_s, timeout_s);
    SqliteRecorder recorder(&shard, cell.id, ShardCheckpointDir(o.shard_dir, cell.id), &StopFlag());
    out = RunAttempt(*LoadCell(shard, cell.id), recorder, attempt, &beat.timed_out(), timeout_s);
    FinishCell(shard, cell.id, live.pid, out.status, out.error);
  }  // the shard is closed before the .live file says the attempt ended: a reader then finds it complete
  live.status = out.status;
  live.heartbeat = live.ended_at = NowSeconds();
  WriteLive(live_path, live);
  return out.code;
}

}  // namespace

int RunShardWorker(const WorkerOptions& o) {
  if (o.cell_id.empty()) {
    fmt::print(stderr, "worker: --shard-dir needs --cell ID\n");
    return kWorkerUsage;
  }
  CellFile file;
  Cell cell;
  try {
    file = ReadCellFile(o.shard_dir, o.cell_id);
    cell = CellFromConfig(file.config, file.experiment);
    if (cell.id != o.cell_id)
      throw std::runtime_error(fmt::format("the config in {} has id {}, not {} (edited by hand?)",
                                           ShardCellFile(o.shard_dir, o.cell_id), cell.id, o.cell_id));
  } catch (const std::exception& e) {
    fmt::print(stderr, "worker: {}\n", e.what());
    return kWorkerUsage;
  }
  const Prior prior = InspectPriorAttempts(o);
  if (!prior.block.empty()) {
    fmt::print(stderr, "worker: {}\n", prior.block);
    return prior.code;
  }
  LiveState live;
  live.status = "running";
  live.host = HostName();
  live.pid = getpid();
  live.slurm_job = SlurmJobId();
  live.started_at = live.heartbeat = NowSeconds();
  return RunShardAttempt(o, cell, file, prior, live);
}

}  // namespace harness

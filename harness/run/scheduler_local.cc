// The local process pool. Single-threaded: a loop launches workers up to `jobs`, reaps them with
// waitpid(WNOHANG), enforces timeouts, and reacts to SIGINT/SIGTERM. Each worker's stdout and stderr go to
// <db dir>/logs/<cell id>.log (appended per attempt); a failure stores the tail of this attempt's part.
// Workers get PR_SET_PDEATHSIG=SIGTERM, so when the launcher dies (even by kill -9) they still reach a
// checkpoint and mark themselves interrupted; if they die too, the next run finds their rows `running` with a
// dead pid and reruns them (select.cc).
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <thread>

#include "harness/run/progress.h"
#include "harness/run/scheduler.h"
#include "harness/run/worker.h"
#include "harness/store/cells.h"
#include "methods/evaluation.h"
#include "methods/method.h"

namespace harness {
namespace {

using Clock = std::chrono::steady_clock;

volatile sig_atomic_t g_signals = 0;
void OnSignal(int) { g_signals = g_signals + 1; }

// Installs the launcher's SIGINT/SIGTERM handlers for its lifetime and restores the previous ones after.
class StopSignals {
 public:
  StopSignals() {
    g_signals = 0;
    struct sigaction sa = {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ = {}, old_term_ = {};
};

struct Child {
  const Cell* cell = nullptr;
  int attempt_in_run = 1;
  pid_t pid = 0;
  Clock::time_point started;
  std::optional<Clock::time_point> term_sent;
  bool timed_out = false;
  double timeout_s = 0;
  std::string log_path;
  std::uintmax_t log_offset = 0;
};

std::string SelfExe() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the psl-harness binary (/proc/self/exe)");
  return p.string();
}

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// The last `max_bytes` the worker wrote during this attempt.
std::string LogTail(const std::string& path, std::uintmax_t offset, std::uintmax_t max_bytes = 4000) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::uintmax_t size = static_cast<std::uintmax_t>(in.tellg());
  const std::uintmax_t from = std::max(offset, size > max_bytes ? size - max_bytes : 0);
  in.seekg(static_cast<std::streamoff>(from));
  std::string text(size - from, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return text;
}

pid_t SpawnWorker(const std::string& binary, const SchedulerOptions& o, const Cell& cell, const std::string& log) {
  std::filesystem::create_directories(std::filesystem::path(log).parent_path());
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot open log {}: {}", log, std::strerror(errno)));
  const std::string stale = fmt::format("{}", o.stale_after_s);
  std::vector<std::string> args = {binary, "worker", "--db", o.db_path, "--cell", cell.id, "--stale-after", stale};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(kWorkerInterrupted);  // the launcher died before prctl took effect
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    execv(argv[0], argv.data());
    dprintf(STDERR_FILENO, "cannot exec %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  close(fd);
  return pid;
}

std::vector<std::string> SelectedIds(const Selection& selection) {
  std::vector<std::string> ids;
  for (const Selected& s : selection.to_run) ids.push_back(s.cell->id);
  return ids;
}

// Episodes the selected cells will record (the ETA's unit); a method missing from the registry counts as a learner.
int64_t PlannedEpisodes(const Selection& selection) {
  int64_t total = 0;
  for (const Selected& s : selection.to_run) {
    const methods::MethodInfo* info = methods::FindMethod(s.cell->method);
    total += methods::PlannedEpisodes(s.cell->budget, info == nullptr || info->learns);
  }
  return total;
}

std::string Describe(const Cell& c) {
  return fmt::format("{} {} seed={} ({})", c.method, c.task, c.seed, c.id.substr(0, 10));
}

class Pool {
 public:
  Pool(Store& store, const Selection& selection, const SchedulerOptions& o)
      : store_(store), o_(o), binary_(o.worker_binary.empty() ? SelfExe() : o.worker_binary),
        progress_(&store, SelectedIds(selection), PlannedEpisodes(selection)) {
    for (const Selected& s : selection.to_run) queue_.push_back({s.cell, 1});
  }
  RunSummary Run();

 private:
  void Launch(const Cell* cell, int attempt_in_run);
  void Reap();
  void Finished(const Child& child, int status);
  void Failed(const Child& child, const std::string& reason);
  void Interrupted(const Child& child, const std::string& reason);
  void EnforceLimits();
  void Progress() { progress_.Update(summary_.done, static_cast<int>(running_.size()), summary_.failed); }

  Store& store_;
  const SchedulerOptions& o_;
  std::string binary_;
  ProgressReporter progress_;
  std::deque<std::pair<const Cell*, int>> queue_;
  std::vector<Child> running_;
  RunSummary summary_;
  bool stop_announced_ = false;
};

void Pool::Launch(const Cell* cell, int attempt_in_run) {
  Child c;
  c.cell = cell;
  c.attempt_in_run = attempt_in_run;
  c.log_path = LogPathFor(o_.db_path, cell->id);
  std::error_code ec;
  c.log_offset = std::filesystem::exists(c.log_path) ? std::filesystem::file_size(c.log_path, ec) : 0;
  c.timeout_s = o_.timeout_s >= 0 ? o_.timeout_s : cell->budget.cell_timeout_s;
  c.started = Clock::now();
  c.pid = SpawnWorker(binary_, o_, *cell, c.log_path);
  running_.push_back(c);
  summary_.started += 1;
  progress_.Event(fmt::format("start  [{}] {}{}", cell->index, Describe(*cell),
                              attempt_in_run > 1 ? fmt::format(" (retry {}/{})", attempt_in_run - 1, o_.retries) : ""));
}

void Pool::Failed(const Child& child, const std::string& reason) {
  const std::string tail = LogTail(child.log_path, child.log_offset);
  const std::string error = tail.empty() ? reason : fmt::format("{}\n--- stderr tail ---\n{}", reason, tail);
  if (!FinishCell(store_, child.cell->id, child.pid, "failed", error))
    FailUnclaimed(store_, child.cell->id, error + "\n(the worker died before it claimed the cell)");
  const bool retry = child.attempt_in_run <= o_.retries && g_signals == 0;
  progress_.Event(fmt::format("FAILED [{}] {}: {}{} (log: {})", child.cell->index, Describe(*child.cell), reason,
                              retry ? ", retrying" : "", child.log_path));
  if (retry) {
    queue_.push_back({child.cell, child.attempt_in_run + 1});
  } else {
    summary_.failed += 1;
  }
}

void Pool::Interrupted(const Child& child, const std::string& reason) {
  FinishCell(store_, child.cell->id, child.pid, "interrupted", reason);
  summary_.interrupted += 1;
  progress_.Event(fmt::format("interrupted [{}] {}", child.cell->index, Describe(*child.cell)));
}

void Pool::Finished(const Child& child, int status) {
  const double wall = Seconds(child.started);
  const std::string timeout = fmt::format("timed out after {} s (cell_timeout_s / --timeout)", child.timeout_s);
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    if (code == kWorkerDone) {
      summary_.done += 1;
      progress_.Event(fmt::format("done   [{}] {} in {:.1f} s", child.cell->index, Describe(*child.cell), wall));
    } else if (code == kWorkerInterrupted) {
      if (child.timed_out) Failed(child, timeout + ", stopped at a checkpoint");
      else Interrupted(child, "stopped by a signal");
    } else if (code == kWorkerBusy) {
      summary_.busy += 1;
      progress_.Event(fmt::format("skip   [{}] {}: held by another live process", child.cell->index,
                                  Describe(*child.cell)));
    } else {
      Failed(child, fmt::format("worker exited with code {}", code));
    }
    return;
  }
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (child.timed_out) Failed(child, timeout + fmt::format(", killed by signal {}", sig));
  else if (child.term_sent) Interrupted(child, fmt::format("killed by signal {} while stopping", sig));
  else Failed(child, fmt::format("killed by signal {} ({})", sig, strsignal(sig)));
}

void Pool::Reap() {
  int status = 0;
  pid_t pid;
  while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
    for (size_t i = 0; i < running_.size(); ++i) {
      if (running_[i].pid != pid) continue;
      const Child child = running_[i];
      running_.erase(running_.begin() + static_cast<long>(i));
      Finished(child, status);
      break;
    }
  }
}

// Timeouts, and the stop protocol: SIGTERM once, SIGKILL after grace_s (or at once on a second signal).
void Pool::EnforceLimits() {
  const bool stopping = g_signals > 0;
  if (stopping && !stop_announced_) {
    stop_announced_ = true;
    progress_.Event(fmt::format("stopping: no new cells; {} running cell(s) get SIGTERM and {} s to checkpoint "
                                "(signal again to kill them now)",
                                running_.size(), o_.grace_s));
  }
  for (Child& c : running_) {
    if (!c.term_sent && c.timeout_s > 0 && Seconds(c.started) > c.timeout_s) c.timed_out = true;
    if (!c.term_sent && (stopping || c.timed_out)) {
      kill(c.pid, SIGTERM);
      c.term_sent = Clock::now();
    }
    if (c.term_sent && (g_signals > 1 || Seconds(*c.term_sent) > o_.grace_s)) kill(c.pid, SIGKILL);
  }
}

RunSummary Pool::Run() {
  for (;;) {
    while (g_signals == 0 && static_cast<int>(running_.size()) < o_.jobs && !queue_.empty()) {
      auto [cell, attempt] = queue_.front();
      queue_.pop_front();
      Launch(cell, attempt);
    }
    Reap();
    if (running_.empty() && (queue_.empty() || g_signals > 0)) break;
    EnforceLimits();
    Progress();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  progress_.Finish();
  summary_.stopped = g_signals > 0;
  return summary_;
}

}  // namespace

RunSummary RunLocal(Store& store, const Selection& selection, const SchedulerOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument(fmt::format("--jobs must be at least 1 (got {})", options.jobs));
  for (const Selected& s : selection.to_run) {
    if (s.reason != "forced") continue;
    ResetCellResults(store, s.cell->id);
    std::filesystem::remove_all(CheckpointDirFor(options.db_path, s.cell->id));
  }
  StopSignals signals;
  Pool pool(store, selection, options);
  return pool.Run();
}

}  // namespace harness

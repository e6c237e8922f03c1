#include "harness/run/slurm.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

#include "harness/api/errors.h"
#include "harness/store/shard.h"

namespace harness {
namespace {

struct CommandResult {
  int code = -1;                // exit code; -1 when it could not run or died by a signal
  std::string out, err;
};

// Runs argv[0] (found on PATH) without a shell; stdout through a pipe, stderr through a temporary file, so
// neither can fill up and block the other.
CommandResult RunCommand(const std::vector<std::string>& args) {
  CommandResult r;
  FILE* err_file = std::tmpfile();
  int out_pipe[2];
  if (!err_file || pipe(out_pipe) != 0) throw std::runtime_error(fmt::format("cannot run {}: no pipe", args[0]));
  std::vector<char*> argv;
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(fmt::format("cannot run {}: fork failed", args[0]));
  if (pid == 0) {
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(fileno(err_file), STDERR_FILENO);
    close(out_pipe[0]);
    execvp(argv[0], argv.data());
    dprintf(STDERR_FILENO, "cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  close(out_pipe[1]);
  char buf[4096];
  ssize_t n;
  while ((n = read(out_pipe[0], buf, sizeof(buf))) > 0) r.out.append(buf, static_cast<size_t>(n));
  close(out_pipe[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::rewind(err_file);
  while ((n = static_cast<ssize_t>(std::fread(buf, 1, sizeof(buf), err_file))) > 0) r.err.append(buf, static_cast<size_t>(n));
  std::fclose(err_file);
  return r;
}

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \n\t"), e = s.find_last_not_of(" \n\t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// A word for bash: single-quoted.
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string JoinComma(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

std::vector<std::string> SbatchLines(const Grid& grid, const std::vector<const Cell*>& cells, const SlurmOptions& o) {
  const std::string out_dir = (std::filesystem::path(o.results_dir) / "slurm").string();
  std::vector<std::string> lines = {
      fmt::format("--job-name=psl-{}", grid.name),
      fmt::format("--array={}", ArraySpec(cells.size(), o.max_parallel)),
      fmt::format("--cpus-per-task={}", CpusPerTask(cells)),
      fmt::format("--mem={}", o.mem),
  };
  if (const std::optional<int> minutes = TimeLimitMinutes(cells, o.timeout_s))
    lines.push_back(fmt::format("--time={}", *minutes));
  lines.push_back("--requeue");
  lines.push_back(fmt::format("--signal=B:USR1@{}", kSlurmSignalLeadS));
  lines.push_back("--open-mode=append");
  lines.push_back(fmt::format("--output={}/%A_%a.out", out_dir));
  if (!o.partition.empty()) lines.push_back("--partition=" + o.partition);
  if (!o.account.empty()) lines.push_back("--account=" + o.account);
  if (o.gpus_per_cell > 0) lines.push_back(fmt::format("--gres=gpu:{}", o.gpus_per_cell));
  for (const std::string& a : o.extra_args) {
    if (a.empty() || a[0] != '-' || a.find('\n') != std::string::npos)
      throw UsageError(fmt::format("--slurm-arg '{}': give one sbatch option per --slurm-arg, e.g. --slurm-arg=--qos=low", a));
    lines.push_back(a);
  }
  return lines;
}

// The part of the script after the cell is known: run the worker, turn signals into a checkpoint, requeue.
constexpr const char* kScriptBody = R"SH(LOG="$RESULTS/logs/$CELL.log"
mkdir -p "$RESULTS/logs"
echo "=== slurm ${{SLURM_ARRAY_JOB_ID}}_${{SLURM_ARRAY_TASK_ID}} (job $SLURM_JOB_ID, restart ${{SLURM_RESTART_COUNT:-0}}) on $(hostname) at $(date '+%F %T')" >> "$LOG"
"$PSL_HARNESS" worker --shard-dir "$RESULTS" --cell "$CELL" --stale-after {stale}{timeout} >> "$LOG" 2>&1 &
worker=$!
# scancel, scontrol requeue and preemption send SIGTERM to every process of the task: the worker checkpoints
# and exits (its cell is then interrupted, and Slurm requeues the task when that was asked for). Near the time
# limit Slurm sends USR1 to this script alone: the worker stops at a checkpoint and the task requeues itself,
# so a cell longer than the limit resumes in a new allocation.
near_limit=0
trap 'near_limit=1; kill -TERM $worker 2>/dev/null' USR1
trap 'kill -TERM $worker 2>/dev/null' TERM
while :; do wait $worker; rc=$?; kill -0 $worker 2>/dev/null || break; done
wait $worker 2>/dev/null; last=$?; [ $last -ne 127 ] && rc=$last
if [ $near_limit = 1 ] && [ $rc = {interrupted} ]; then
  echo "=== near the time limit: requeueing to resume from the checkpoint" >> "$LOG"
  scontrol requeue "$SLURM_JOB_ID"
fi
exit $rc
)SH";

}  // namespace

std::string ArraySpec(size_t n_tasks, int max_parallel) {
  if (n_tasks == 0) throw std::invalid_argument("ArraySpec: an array needs at least one task");
  std::string spec = n_tasks == 1 ? "0" : fmt::format("0-{}", n_tasks - 1);
  if (max_parallel > 0) spec += fmt::format("%{}", max_parallel);
  return spec;
}

int CpusPerTask(const std::vector<const Cell*>& cells) {
  int64_t cpus = 1;
  for (const Cell* c : cells)
    if (c->params.Has("rl.threads")) cpus = std::max(cpus, c->params.GetInt("rl.threads"));
  return static_cast<int>(cpus);
}

std::optional<int> TimeLimitMinutes(const std::vector<const Cell*>& cells, double timeout_s) {
  double longest = 0;
  for (const Cell* c : cells) {
    const double limit = timeout_s >= 0 ? timeout_s : c->budget.cell_timeout_s;
    if (limit <= 0) return std::nullopt;
    longest = std::max(longest, limit);
  }
  return static_cast<int>(std::ceil((longest + kSlurmTimeMarginS) / 60.0));
}

std::string BatchScript(const Grid& grid, const std::vector<const Cell*>& cells, const SlurmOptions& o) {
  std::string s = "#!/bin/bash\n";
  s += fmt::format("# Written by `psl-harness run --backend slurm`: grid {} ({}), budget {}, {} cell(s).\n", grid.name,
                   grid.path, grid.budget_name, cells.size());
  s += "# Array task i runs CELLS[i] and writes its own shard under RESULTS/shards/<cell>/; merge them into the\n";
  s += "# main store with `psl-harness collect`. Worker output: RESULTS/logs/<cell>.log.\n";
  for (const std::string& line : SbatchLines(grid, cells, o)) s += "#SBATCH " + line + "\n";
  s += "set -u\n";
  s += fmt::format("RESULTS={}\nPSL_HARNESS={}\nCELLS=(\n", Quote(o.results_dir), Quote(o.worker_binary));
  for (size_t i = 0; i < cells.size(); ++i) {
    const Cell& c = *cells[i];
    s += fmt::format("  {}  # {}: [{}] {} {} seed={}\n", c.id, i, c.index, c.method, c.task, c.seed);
  }
  s += ")\nCELL=${CELLS[$SLURM_ARRAY_TASK_ID]}\n";
  const std::string timeout = o.timeout_s >= 0 ? fmt::format(" --timeout {}", o.timeout_s) : "";
  s += fmt::format(kScriptBody, fmt::arg("stale", o.stale_after_s), fmt::arg("timeout", timeout),
                   fmt::arg("interrupted", 3));
  return s;
}

std::string SubmitBatch(const std::string& script_path) {
  const CommandResult r = RunCommand({"sbatch", "--parsable", script_path});
  if (r.code != 0)
    throw std::runtime_error(fmt::format("sbatch {} failed (exit {}): {}", script_path, r.code, Trim(r.err + r.out)));
  const std::string job = Trim(r.out.substr(0, r.out.find(';')));
  if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error(fmt::format("sbatch printed no job id: '{}'", Trim(r.out)));
  return job;
}

std::optional<std::vector<SlurmTaskState>> QueueStates(const std::vector<std::string>& array_jobs, std::string* error) {
  const CommandResult r = RunCommand({"squeue", "--me", "--noheader", "--array", "--format=%F|%K|%A|%T|%r"});
  if (r.code != 0) {
    *error = fmt::format("squeue failed (exit {}): {}", r.code, Trim(r.err + r.out));
    return std::nullopt;
  }
  const std::set<std::string> wanted(array_jobs.begin(), array_jobs.end());
  std::vector<SlurmTaskState> states;
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string x; std::getline(fields, x, '|');) f.push_back(Trim(x));
    if (f.size() < 5 || !wanted.count(f[0])) continue;
    SlurmTaskState t{f[0], -1, f[2], f[3], f[4]};
    if (!f[1].empty() && f[1].find_first_not_of("0123456789") == std::string::npos) t.task_id = std::stoll(f[1]);
    states.push_back(t);
  }
  return states;
}

std::optional<std::map<std::string, std::string>> AccountingStates(const std::vector<std::string>& array_jobs,
                                                                   std::string* error) {
  if (array_jobs.empty()) return std::map<std::string, std::string>{};
  const CommandResult r =
      RunCommand({"sacct", "--noheader", "--parsable2", "--allocations", "--jobs=" + JoinComma(array_jobs),
                  "--format=JobID,State"});
  if (r.code != 0 || r.out.find("accounting storage is disabled") != std::string::npos) {
    *error = fmt::format("sacct cannot answer: {}", Trim(r.err + r.out));
    return std::nullopt;
  }
  std::map<std::string, std::string> states;
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t bar = line.find('|');
    if (bar == std::string::npos) continue;
    std::string state = Trim(line.substr(bar + 1));
    states[Trim(line.substr(0, bar))] = state.substr(0, state.find(' '));  // "CANCELLED by 0" -> CANCELLED
  }
  return states;
}

}  // namespace harness

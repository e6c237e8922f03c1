// `psl-harness status [GRID]`: cells per status, running cells with their liveness, failures with their
// reasons, and the fail.* metrics methods recorded (expected failures such as "IK found no solution").
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "harness/cli/cli.h"
#include "harness/grid/grid.h"
#include "harness/run/slurm.h"
#include "harness/store/cells.h"
#include "harness/store/shard.h"

namespace harness::cli {
namespace {

struct StatusArgs {
  std::string grid;
  std::string budget;
  std::string db = "results/psl.db";
  int max_failures = 20;
};

constexpr int kFirstSlurmSchema = 3;  // the schema that added slurm_jobs and slurm_tasks

constexpr const char* kStatuses[] = {"done", "running", "pending", "interrupted", "failed"};

// The first line of an error (its reason) and the last non-empty line of the stderr tail below it.
std::string ShortError(const std::string& error) {
  const std::string first = error.substr(0, error.find('\n'));
  size_t end = error.find_last_not_of("\n ");
  if (end == std::string::npos || error.find('\n') == std::string::npos) return first;
  const size_t begin = error.rfind('\n', end);
  const std::string last = error.substr(begin + 1, end - begin);
  return last == first ? first : fmt::format("{} | {}", first, last);
}

void PrintCounts(const std::string& title, const std::vector<CellRow>& rows, int not_registered) {
  std::map<std::string, int> counts;
  for (const CellRow& r : rows) counts[r.status] += 1;
  std::string line = fmt::format("{}: {} cells", title, rows.size() + not_registered);
  for (const char* s : kStatuses) line += fmt::format(", {} {}", counts[s], s);
  if (not_registered > 0) line += fmt::format(", {} never run", not_registered);
  fmt::print("{}\n", line);
}

void PrintRunning(const std::vector<CellRow>& rows, double stale_after_s) {
  const double now = NowSeconds();
  for (const CellRow& r : rows) {
    if (r.status != "running") continue;
    const double beat = r.heartbeat > 0 ? r.heartbeat : r.started_at;
    fmt::print("  running  {} {} seed={} ({}) on {} pid {}, heartbeat {:.0f} s ago{}\n", r.method, r.task, r.seed,
               r.id.substr(0, 10), r.host, r.pid, now - beat,
               HolderAlive(r, now, stale_after_s) ? "" : "  [dead: the next run reruns it]");
  }
}

void PrintFailures(const std::vector<CellRow>& rows, int max_failures) {
  int shown = 0, total = 0;
  for (const CellRow& r : rows) {
    if (r.status != "failed") continue;
    total += 1;
    if (shown++ >= max_failures) continue;
    fmt::print("  failed   {} {} seed={} ({}) after {} attempt(s): {}\n", r.method, r.task, r.seed,
               r.id.substr(0, 10), r.attempts, ShortError(r.error));
  }
  if (total > max_failures) fmt::print("  ... and {} more failed cells\n", total - max_failures);
}

// fail.* metrics (why episodes failed) summed per method and task, with the share of evaluation episodes.
void PrintFailMetrics(Store& store, const std::vector<CellRow>& rows) {
  Stmt q(store.db(), "SELECT substr(key, 6), SUM(value) FROM metrics WHERE cell_id = ? AND key LIKE 'fail.%' "
                     "GROUP BY key");
  Stmt evals(store.db(), "SELECT COUNT(*) FROM episodes WHERE cell_id = ? AND phase = 'eval'");
  struct Totals {
    std::map<std::string, double> reasons;
    int64_t eval_episodes = 0;
    int cells = 0;
  };
  std::map<std::pair<std::string, std::string>, Totals> by_method_task;
  for (const CellRow& r : rows) {
    Totals& t = by_method_task[{r.method, r.task}];
    bool any = false;
    q.Bind(1, r.id);
    while (q.Step()) {
      t.reasons[q.Text(0)] += q.Double(1);
      any = true;
    }
    q.Reset();
    if (!any) continue;
    t.cells += 1;
    evals.Bind(1, r.id);
    if (evals.Step()) t.eval_episodes += evals.Int(0);
    evals.Reset();
  }
  bool header = false;
  for (const auto& [method_task, t] : by_method_task) {
    if (t.reasons.empty()) continue;
    if (!header) fmt::print("  why episodes failed (fail.* metrics, share of evaluation episodes):\n");
    header = true;
    std::string line;
    for (const auto& [reason, count] : t.reasons) {
      line += fmt::format("{}{} {:g}", line.empty() ? "" : ", ", reason, count);
      if (t.eval_episodes > 0) line += fmt::format(" ({:.2f})", count / static_cast<double>(t.eval_episodes));
    }
    fmt::print("    {} {}: {}; {} evaluation episodes in {} cell(s)\n", method_task.first, method_task.second, line,
               t.eval_episodes, t.cells);
  }
}

void PrintReport(Store& store, const std::string& title, const std::vector<CellRow>& rows, int not_registered,
                 const StatusArgs& a) {
  PrintCounts(title, rows, not_registered);
  PrintRunning(rows, kDefaultStaleAfterS);
  PrintFailures(rows, a.max_failures);
  PrintFailMetrics(store, rows);
}

std::string CountsLine(const std::map<std::string, int>& counts) {
  std::string line;
  for (const auto& [what, n] : counts) line += fmt::format("{}{} {}", line.empty() ? "" : ", ", n, what);
  return line;
}

// Cells whose latest shard attempt (in any results directory of the grid) says something the store does not
// know yet: a newer attempt, or another status.
int UncollectedCells(Store& store, const std::string& experiment, const std::vector<CellRow>& rows) {
  const std::vector<std::string> dirs = ResultsDirsOf(store, experiment, "");
  int n = 0;
  for (const CellRow& r : rows) {
    for (const std::string& dir : dirs) {
      const std::vector<int64_t> attempts = ShardAttempts(dir, r.id);
      if (attempts.empty()) continue;
      const std::optional<LiveState> live = ReadLive(ShardLivePath(dir, r.id, attempts.back()));
      if (attempts.back() > r.attempts || (live && live->status != r.status && r.status != "done")) {
        n += 1;
        break;
      }
    }
  }
  return n;
}

// The grid's Slurm tasks: queue states from squeue, final states from sacct where the cluster keeps them, and
// shards not merged yet.
void PrintSlurm(Store& store, const Grid& grid, const std::vector<CellRow>& rows, const StatusArgs& a) {
  const SubmittedTasks sub = LoadSubmittedTasks(store, grid.name, true);
  if (sub.array_jobs.empty()) return;
  std::map<std::string, const CellRow*> by_id;
  for (const CellRow& r : rows) by_id[r.id] = &r;
  std::map<std::string, int> queue;
  std::vector<std::string> running;
  int tasks = 0;
  for (const SubmittedTask& t : sub.tasks) {
    if (!by_id.count(t.cell_id)) continue;
    tasks += 1;
    const std::string state = t.queue ? t.queue->state : "not queued";
    queue[t.queue && t.queue->state == "PENDING" ? fmt::format("PENDING ({})", t.queue->reason) : state] += 1;
    if (!t.queue || t.queue->state != "RUNNING") continue;
    const CellRow& r = *by_id[t.cell_id];
    running.push_back(fmt::format("  slurm    {}_{} (job {}) RUNNING  {} {} seed={} ({})", t.array_job, t.task_id,
                                  t.queue->job_id, r.method, r.task, r.seed, r.id.substr(0, 10)));
  }
  std::string jobs;
  for (const std::string& j : sub.array_jobs) jobs += (jobs.empty() ? "" : ", ") + j;
  fmt::print("slurm: job(s) {}; {} task(s) of this grid's cells", jobs, tasks);
  if (sub.queue_known) fmt::print(": {}\n", CountsLine(queue));
  else fmt::print("; squeue: {}\n", sub.queue_error);
  for (const std::string& line : running) fmt::print("{}\n", line);
  std::string error;
  if (const auto acct = AccountingStates(sub.array_jobs, &error)) {
    std::map<std::string, int> finals;
    for (const auto& [task, state] : *acct) finals[state] += 1;
    fmt::print("  sacct: {}\n", finals.empty() ? "no finished tasks yet" : CountsLine(finals));
  } else {
    fmt::print("  sacct: not available here ({}); finished tasks show in the shards\n", error.substr(0, 120));
  }
  if (const int n = UncollectedCells(store, grid.name, rows); n > 0)
    fmt::print("  {} cell(s) have shard results not merged yet: psl-harness collect {} --db {}\n", n, a.grid, a.db);
}

void StatusOfGrid(Store& store, const StatusArgs& a) {
  const Grid grid = LoadGrid(a.grid, a.budget.empty() ? std::nullopt : std::optional<std::string>(a.budget));
  std::vector<CellRow> rows;
  int missing = 0;
  for (const Cell& c : grid.cells) {
    std::optional<CellRow> row = LoadCell(store, c.id);
    if (row) rows.push_back(*row);
    else missing += 1;
  }
  PrintReport(store, fmt::format("{} (budget {})", grid.name, grid.budget_name), rows, missing, a);
  if (store.SchemaVersion() >= kFirstSlurmSchema) PrintSlurm(store, grid, rows, a);
}

void StatusOfAll(Store& store, const StatusArgs& a) {
  Stmt experiments(store.db(), "SELECT name FROM experiments ORDER BY created_at");
  bool any = false;
  while (experiments.Step()) {
    any = true;
    const std::string name = experiments.Text(0);
    Stmt ids(store.db(), "SELECT cell_id FROM experiment_cells WHERE experiment = ? ORDER BY registered_at, cell_index");
    ids.Bind(1, name);
    std::vector<CellRow> rows;
    while (ids.Step())
      if (std::optional<CellRow> row = LoadCell(store, ids.Text(0))) rows.push_back(*row);
    PrintReport(store, name, rows, 0, a);
  }
  if (!any) fmt::print("no experiments in {}\n", a.db);
}

// The first schema with everything status reads outside the Slurm tables (v3 only added those), so status also
// reads a database that a launcher of an older build still runs on.
constexpr int kOldestStatusSchema = 2;

void Status(const StatusArgs& a) {
  Store store = Store::OpenReadOnly(a.db);
  const int version = store.SchemaVersion();
  if (version < kOldestStatusSchema || version > CurrentSchemaVersion()) store.RequireCurrentSchema();
  if (a.grid.empty()) StatusOfAll(store, a);
  else StatusOfGrid(store, a);
}

}  // namespace

void AddStatusCommand(CLI::App& app) {
  auto a = std::make_shared<StatusArgs>();
  CLI::App* cmd = app.add_subcommand("status", "cells per status, failures with reasons, fail.* metrics");
  cmd->add_option("grid", a->grid, "grid YAML file (default: every experiment in the database)");
  cmd->add_option("--budget", a->budget, "budget preset the grid was run with (default: the grid's)");
  cmd->add_option("--db", a->db, "SQLite database")->capture_default_str();
  cmd->add_option("--max-failures", a->max_failures, "failed cells to list")->capture_default_str();
  cmd->callback([a] { Status(*a); });
}

}  // namespace harness::cli

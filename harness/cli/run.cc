// `psl-harness run GRID` (the launcher) and `psl-harness worker` (one cell in this process).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "harness/cli/cli.h"
#include "harness/grid/grid.h"
#include "harness/run/scheduler.h"
#include "harness/run/worker.h"
#include "harness/store/cells.h"

namespace harness::cli {
namespace {

struct RunArgs {
  std::string grid;
  std::string budget;
  std::string db = "results/psl.db";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string filter;
  bool dry_run = false;
  bool rerun_failed = false;
  bool force = false;
  int retries = 0;
  double timeout_s = -1;
  bool expect_none = false;
  double stale_after_s = kDefaultStaleAfterS;
  double grace_s = 10;
};

std::string ResumeCommand(const RunArgs& a) {
  std::string cmd = fmt::format("psl-harness run {} --db {}", a.grid, a.db);
  if (!a.budget.empty()) cmd += " --budget " + a.budget;
  if (!a.filter.empty()) cmd += fmt::format(" --filter '{}'", a.filter);
  return cmd;
}

std::string ReasonCounts(const Selection& s) {
  std::map<std::string, int> counts;
  for (const Selected& x : s.to_run) counts[x.reason] += 1;
  std::string out;
  for (const auto& [reason, n] : counts) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", n, reason);
  return out.empty() ? "" : " (" + out + ")";
}

void PrintPlan(const Grid& grid, size_t n_selected, const Selection& s) {
  fmt::print(stderr, "grid {} ({}): {} cells, budget {}", grid.name, grid.path, grid.cells.size(), grid.budget_name);
  if (n_selected != grid.cells.size()) fmt::print(stderr, ", {} selected by --filter", n_selected);
  fmt::print(stderr, "\n  to run: {}{}\n", s.to_run.size(), ReasonCounts(s));
  if (s.done + s.failed + s.running_elsewhere > 0)
    fmt::print(stderr, "  skipped: {} done (--force reruns), {} failed (--rerun-failed reruns), {} running elsewhere\n",
               s.done, s.failed, s.running_elsewhere);
}

void PrintCells(const Selection& s) {
  for (const Selected& x : s.to_run)
    fmt::print("{:>5}  {:<11}  {:<10}  {:<12}  seed={:<4}  {}\n", x.cell->index, x.reason, x.cell->method,
               x.cell->task, x.cell->seed, x.cell->id);
}

// Reads which cells exist without writing anything (for --dry-run and --expect-none).
Selection SelectReadOnly(const std::string& db, const std::vector<const Cell*>& cells, const SchedulerOptions& o) {
  if (!std::filesystem::exists(db)) return SelectCells(nullptr, cells, o);
  Store store = Store::OpenReadOnly(db);
  if (store.SchemaVersion() == 0) return SelectCells(nullptr, cells, o);
  store.RequireCurrentSchema();
  return SelectCells(&store, cells, o);
}

void Run(const RunArgs& a) {
  // Everything that can be wrong with the input is checked before the database is touched.
  const Grid grid = LoadGrid(a.grid, a.budget.empty() ? std::nullopt : std::optional<std::string>(a.budget));
  CellFilter filter;
  if (!a.filter.empty()) {
    filter = ParseCellFilter(a.filter);
    CheckFilterKeys(filter, grid);
  }
  std::vector<const Cell*> cells;
  for (const Cell& c : grid.cells)
    if (Matches(filter, c)) cells.push_back(&c);
  SchedulerOptions o;
  o.db_path = a.db;
  o.jobs = a.jobs;
  o.rerun_failed = a.rerun_failed;
  o.force = a.force;
  o.retries = a.retries;
  o.timeout_s = a.timeout_s;
  o.stale_after_s = a.stale_after_s;
  o.grace_s = a.grace_s;

  if (a.dry_run || a.expect_none) {
    const Selection s = SelectReadOnly(a.db, cells, o);
    PrintPlan(grid, cells.size(), s);
    if (a.dry_run) {
      PrintCells(s);
      return;
    }
    if (!s.to_run.empty()) {
      PrintCells(s);
      fmt::print(stderr, "--expect-none: {} cell(s) would run\n", s.to_run.size());
      throw CommandExit{3};
    }
  }
  Store store = Store::Open(a.db);
  store.Migrate();
  RegisterGrid(store, grid);
  const Selection s = SelectCells(&store, cells, o);
  if (!a.expect_none) PrintPlan(grid, cells.size(), s);
  if (s.to_run.empty()) {
    fmt::print(stderr, "nothing to run\n");
    return;
  }
  fmt::print(stderr, "running {} cell(s) with {} worker process(es); logs in {}\n", s.to_run.size(), o.jobs,
             std::filesystem::path(LogPathFor(a.db, "x")).parent_path().string());
  const RunSummary r = RunLocal(store, grid.name, s, o);
  fmt::print(stderr, "finished: {} done, {} failed, {} interrupted{} ({} worker processes started)\n", r.done,
             r.failed, r.interrupted, r.busy ? fmt::format(", {} held elsewhere", r.busy) : "", r.started);
  if (r.stopped || r.interrupted > 0) {
    fmt::print(stderr, "stopped before the grid finished; resume with:\n  {}\n", ResumeCommand(a));
    throw CommandExit{130};
  }
  if (r.failed > 0) {
    fmt::print(stderr, "reasons: psl-harness status {} --db {}\nrerun them: {} --rerun-failed\n", a.grid, a.db,
               ResumeCommand(a));
    throw CommandExit{1};
  }
}

void Worker(WorkerOptions o) {
  const bool by_cell = !o.cell_id.empty();
  const bool by_index = !o.experiment.empty();
  if (by_index && o.index < 0) {
    // One task of a Slurm array: the index comes from the environment.
    if (const char* task = std::getenv("SLURM_ARRAY_TASK_ID")) o.index = std::atoll(task);
  }
  if (by_cell == by_index || (by_index && o.index < 0))
    throw UsageError("worker: give either --cell ID or --experiment NAME --index I (or SLURM_ARRAY_TASK_ID)");
  const int code = RunWorker(o);
  if (code != kWorkerDone) throw CommandExit{code};
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "run the cells of a grid that are missing or not done, in a local "
                                            "process pool (one process per cell)");
  cmd->add_option("grid", a->grid, "grid YAML file, e.g. experiments/smoke.yaml")->required();
  cmd->add_option("--budget", a->budget, "budget preset (smoke | quick | paper); replaces the grid's");
  cmd->add_option("--db", a->db, "SQLite database")->capture_default_str();
  cmd->add_option("--jobs,-j", a->jobs, "worker processes at once (default: number of cores)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--filter", a->filter, "run only matching cells: method=psl,task=RS-*,seq.pose_noise_sigma=0.1");
  cmd->add_flag("--dry-run", a->dry_run, "print the cells that would run and why; write nothing");
  cmd->add_flag("--rerun-failed", a->rerun_failed, "also rerun cells that failed before");
  cmd->add_flag("--force", a->force, "rerun every selected cell from scratch (its rows and checkpoint are deleted)");
  cmd->add_option("--retries", a->retries, "extra attempts per failed cell in this run")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--timeout", a->timeout_s, "wall-clock limit per cell attempt, s (default: budget "
                                             "cell_timeout_s; 0: none)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--expect-none", a->expect_none, "exit 3 without running anything if any cell would run");
  cmd->add_option("--stale-after", a->stale_after_s,
                  "a running cell whose heartbeat is this old (s) belongs to a dead process and is rerun")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--grace", a->grace_s, "after SIGTERM, seconds a cell may take to checkpoint before SIGKILL")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->callback([a] { Run(*a); });
}

void AddWorkerCommand(CLI::App& app) {
  auto o = std::make_shared<WorkerOptions>();
  CLI::App* cmd = app.add_subcommand("worker", "run one cell in this process (started by `run`, or one task of a "
                                               "Slurm array)");
  cmd->add_option("--db", o->db_path, "SQLite database (its schema must be current)")->required();
  cmd->add_option("--cell", o->cell_id, "cell id");
  cmd->add_option("--experiment", o->experiment, "experiment name (with --index)");
  cmd->add_option("--index", o->index, "cell index in the experiment (default: $SLURM_ARRAY_TASK_ID)");
  cmd->add_option("--stale-after", o->stale_after_s, "take over a running cell whose heartbeat is this old, s")
      ->capture_default_str();
  cmd->callback([o] { Worker(*o); });
}

}  // namespace harness::cli

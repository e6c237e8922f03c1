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
#include "harness/run/slurm.h"
#include "harness/run/worker.h"
#include "harness/store/cells.h"
#include "harness/store/merge.h"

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
  // --backend slurm
  std::string backend = "local";
  std::string results_dir;
  std::string partition, account, mem = "4G";
  int max_parallel = 0;
  int gpus_per_cell = 0;
  std::vector<std::string> slurm_args;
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

std::string SelfExe() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the psl-harness binary (/proc/self/exe)");
  return p.string();
}

SlurmOptions SlurmOptionsOf(const RunArgs& a) {
  if (a.results_dir.empty())
    throw UsageError("--backend slurm needs --results-dir DIR: a directory every node sees (shards, checkpoints, "
                     "logs); the database itself stays on this machine");
  SlurmOptions so;
  so.results_dir = std::filesystem::absolute(a.results_dir).lexically_normal().string();
  so.worker_binary = SelfExe();
  so.partition = a.partition;
  so.account = a.account;
  so.max_parallel = a.max_parallel;
  so.gpus_per_cell = a.gpus_per_cell;
  so.mem = a.mem;
  so.extra_args = a.slurm_args;
  so.timeout_s = a.timeout_s;
  so.stale_after_s = a.stale_after_s;
  return so;
}

std::vector<std::string> IdsOf(const std::vector<const Cell*>& cells) {
  std::vector<std::string> ids;
  for (const Cell* c : cells) ids.push_back(c->id);
  return ids;
}

void PrintSlurmPlan(const SlurmPlan& plan) {
  if (plan.queued > 0)
    fmt::print(stderr, "  skipped: {} cell(s) whose task of an earlier submission is still queued or running\n",
               plan.queued);
  for (size_t i = 0; i < plan.cells.size(); ++i)
    fmt::print(stderr, "  task {:>4}: [{}] {:<11} {} {} seed={} ({})\n", i, plan.cells[i]->index, plan.reasons[i],
               plan.cells[i]->method, plan.cells[i]->task, plan.cells[i]->seed, plan.cells[i]->id.substr(0, 10));
}

// --dry-run: the script that would be submitted, from what the store holds now (shards not merged yet count
// as not run: `collect` first for the exact selection); writes nothing.
void DryRunSlurm(const RunArgs& a, const Grid& grid, const std::vector<const Cell*>& cells, const SchedulerOptions& o,
                 const SlurmOptions& so) {
  const Selection s = SelectReadOnly(a.db, cells, o);
  SubmittedTasks submitted;
  if (std::filesystem::exists(a.db)) {
    Store store = Store::OpenReadOnly(a.db);
    if (store.SchemaVersion() == CurrentSchemaVersion()) submitted = LoadSubmittedTasks(store, grid.name, true);
  }
  const SlurmPlan plan = PlanSlurm(s, submitted);
  PrintPlan(grid, cells.size(), s);
  PrintSlurmPlan(plan);
  if (!submitted.queue_error.empty()) fmt::print(stderr, "  note: {}\n", submitted.queue_error);
  if (plan.cells.empty()) {
    fmt::print(stderr, "nothing to submit\n");
    return;
  }
  fmt::print(stderr, "--dry-run: the batch script (not submitted):\n");
  fmt::print("{}", BatchScript(grid, plan.cells, so));
}

void PrintCollected(const MergeReport& r) {
  if (r.cells_with_shards == 0) return;
  fmt::print(stderr, "collected shards of {} cell(s): {} attempt(s) read, {} row(s) and {} cell(s) changed\n",
             r.cells_with_shards, r.attempts_read, r.rows_changed, r.cells_changed);
  for (const ShardProblem& p : r.problems)
    fmt::print(stderr, "  shard not merged: {} ({}){}\n", p.path, p.what, p.latest ? "; the cell reruns" : "");
}

void RunSlurm(const RunArgs& a, const Grid& grid, const std::vector<const Cell*>& cells, const SchedulerOptions& o) {
  const SlurmOptions so = SlurmOptionsOf(a);
  if (a.dry_run) return DryRunSlurm(a, grid, cells, o, so);
  Store store = Store::Open(a.db);
  store.Migrate();
  RegisterGrid(store, grid);
  const SubmittedTasks submitted = LoadSubmittedTasks(store, grid.name, true);
  if (!submitted.queue_known && !submitted.array_jobs.empty())
    throw std::runtime_error(fmt::format("cannot tell which tasks of the grid's earlier jobs are still queued, so "
                                         "nothing is submitted: {}", submitted.queue_error));
  PrintCollected(CollectShards(store, ResultsDirsOf(store, grid.name, so.results_dir), IdsOf(cells), submitted,
                               o.stale_after_s));
  const Selection s = SelectCells(&store, cells, o);
  const SlurmPlan plan = PlanSlurm(s, submitted);
  PrintPlan(grid, cells.size(), s);
  PrintSlurmPlan(plan);
  if (plan.cells.empty()) {
    fmt::print(stderr, "nothing to submit\n");
    return;
  }
  std::string script;
  const std::string job = SubmitSlurm(store, grid, plan, so, &script);
  fmt::print(stderr, "submitted Slurm job {}: {} task(s); script {}\nfollow it:  psl-harness status {} --db {}\n"
                     "merge it:   psl-harness collect {} --db {}\n",
             job, plan.cells.size(), script, a.grid, a.db, a.grid, a.db);
  fmt::print("{}\n", job);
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
  if (a.backend == "slurm") return RunSlurm(a, grid, cells, o);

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
  const RunSummary r = RunLocal(store, s, o);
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
  if (!o.shard_dir.empty()) {
    if (o.cell_id.empty() || !o.experiment.empty())
      throw UsageError("worker --shard-dir DIR needs --cell ID (and no --experiment)");
    const int code = RunWorker(o);
    if (code != kWorkerDone) throw CommandExit{code};
    return;
  }
  if (o.db_path.empty()) throw UsageError("worker: give --db PATH (or --shard-dir DIR)");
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
  cmd->add_option("--backend", a->backend, "local: a process pool here; slurm: one sbatch array (harness/README.md)")
      ->capture_default_str()->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_option("--results-dir", a->results_dir, "slurm: shards, checkpoints and logs, on a filesystem every node sees");
  cmd->add_option("--partition", a->partition, "slurm: partition (default: the cluster's)");
  cmd->add_option("--account", a->account, "slurm: account to charge");
  cmd->add_option("--max-parallel", a->max_parallel, "slurm: array tasks running at once (default: no limit)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gpus-per-cell", a->gpus_per_cell, "slurm: GPUs per task (--gres=gpu:G)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--mem", a->mem, "slurm: memory per task, e.g. 4G")->capture_default_str();
  cmd->add_option("--slurm-arg", a->slurm_args, "slurm: one more sbatch option for the script, e.g. --slurm-arg=--qos=low "
                                                "(repeatable)");
  cmd->callback([a] {
    if (a->backend == "local" && (!a->results_dir.empty() || !a->partition.empty() || !a->account.empty() ||
                                  a->max_parallel > 0 || a->gpus_per_cell > 0 || !a->slurm_args.empty()))
      throw UsageError("--results-dir, --partition, --account, --max-parallel, --gpus-per-cell and --slurm-arg need "
                       "--backend slurm");
    Run(*a);
  });
}

void AddWorkerCommand(CLI::App& app) {
  auto o = std::make_shared<WorkerOptions>();
  CLI::App* cmd = app.add_subcommand("worker", "run one cell in this process (started by `run`, or one task of a "
                                               "Slurm array)");
  cmd->add_option("--db", o->db_path, "SQLite database (its schema must be current)");
  cmd->add_option("--cell", o->cell_id, "cell id");
  cmd->add_option("--experiment", o->experiment, "experiment name (with --index)");
  cmd->add_option("--index", o->index, "cell index in the experiment (default: $SLURM_ARRAY_TASK_ID)");
  cmd->add_option("--stale-after", o->stale_after_s, "take over a running cell whose heartbeat is this old, s")
      ->capture_default_str();
  cmd->add_option("--shard-dir", o->shard_dir, "cluster results directory: read the cell from DIR/cells/ID.json and "
                                               "write a shard of this attempt (a task of `run --backend slurm`)");
  cmd->add_option("--timeout", o->timeout_s, "with --shard-dir: per-attempt limit, s (default: budget "
                                             "cell_timeout_s; 0: none)");
  cmd->callback([o] { Worker(*o); });
}

}  // namespace harness::cli

// `psl-harness collect GRID`: merges the shards that the Slurm tasks of a grid wrote (store/shard.h) into the
// main store, so that status, table and plot see them. Safe to run at any time and any number of times.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "harness/cli/cli.h"
#include "harness/grid/grid.h"
#include "harness/run/slurm.h"
#include "harness/store/cells.h"
#include "harness/store/merge.h"

namespace harness::cli {
namespace {

struct CollectArgs {
  std::string grid;
  std::string budget;
  std::string db = "results/psl.db";
  std::string results_dir;
  double stale_after_s = kDefaultStaleAfterS;
};

void PrintReport(const std::string& grid, const std::vector<std::string>& dirs, const MergeReport& r) {
  std::string where;
  for (const std::string& d : dirs) where += (where.empty() ? "" : ", ") + d;
  fmt::print("collect {}: shards of {} cell(s) in {}: {} attempt(s) merged, {} row(s) and {} cell(s) changed; "
             "{} still running, {} killed mid-run (merged as interrupted)\n",
             grid, r.cells_with_shards, where, r.attempts_read, r.rows_changed, r.cells_changed, r.running, r.killed);
  for (const ShardProblem& p : r.problems)
    fmt::print("  NOT MERGED  cell {} attempt {}: {}: {}{}\n", p.cell_id.substr(0, 10), p.attempt, p.path, p.what,
               p.latest ? " (the cell is not done; the next run reruns it)" : " (a later attempt or the store has it)");
}

void Collect(const CollectArgs& a) {
  const Grid grid = LoadGrid(a.grid, a.budget.empty() ? std::nullopt : std::optional<std::string>(a.budget));
  Store store = Store::Open(a.db);
  store.Migrate();
  RegisterGrid(store, grid);
  const std::string extra =
      a.results_dir.empty() ? "" : std::filesystem::absolute(a.results_dir).lexically_normal().string();
  const std::vector<std::string> dirs = ResultsDirsOf(store, grid.name, extra);
  if (dirs.empty())
    throw UsageError(fmt::format("{} has no Slurm submission of grid '{}'; give --results-dir DIR (the run's "
                                 "--results-dir)", a.db, grid.name));
  const SubmittedTasks submitted = LoadSubmittedTasks(store, grid.name, true);
  if (!submitted.queue_known && !submitted.array_jobs.empty())
    fmt::print(stderr, "collect: {}; running attempts are judged by their heartbeat alone\n", submitted.queue_error);
  std::vector<std::string> ids;
  for (const Cell& c : grid.cells) ids.push_back(c.id);
  const MergeReport r = CollectShards(store, dirs, ids, submitted, a.stale_after_s);
  PrintReport(grid.name, dirs, r);
  for (const ShardProblem& p : r.problems)
    if (p.latest) throw CommandExit{1};
}

}  // namespace

void AddCollectCommand(CLI::App& app) {
  auto a = std::make_shared<CollectArgs>();
  CLI::App* cmd = app.add_subcommand("collect", "merge the result shards of a grid's Slurm tasks into the database "
                                                "(idempotent)");
  cmd->add_option("grid", a->grid, "grid YAML file")->required();
  cmd->add_option("--budget", a->budget, "budget preset the grid was run with (default: the grid's)");
  cmd->add_option("--db", a->db, "SQLite database")->capture_default_str();
  cmd->add_option("--results-dir", a->results_dir, "results directory of the run (default: those its jobs used)");
  cmd->add_option("--stale-after", a->stale_after_s, "a running attempt whose heartbeat is this old (s) is dead")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->callback([a] { Collect(*a); });
}

}  // namespace harness::cli

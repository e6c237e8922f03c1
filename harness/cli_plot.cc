// `psl-harness plot GRID`: runs plots/make_figures.py (matplotlib, /usr/bin/python3) on the grid's stored
// results and writes PNG and PDF figures: learning curves, aggregates, performance profiles, ablation sweeps.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "harness/cli.h"
#include "harness/grid.h"
#include "harness/report_paper.h"

namespace harness::cli {
namespace {

struct PlotArgs {
  std::string grid;
  std::string db = "results/psl.db";
  std::string out;  // default results/figures/<grid name>
  std::optional<std::string> budget;
  int reps = 50000;
};

// The interpreter with matplotlib: /usr/bin/python3 (Debian's), unless PSL_PYTHON names another.
std::string Python() {
  const char* env = std::getenv("PSL_PYTHON");
  return env && *env ? env : "/usr/bin/python3";
}

// Runs argv with MPLBACKEND=Agg and returns its exit status; stdout and stderr pass through.
int RunChild(const std::vector<std::string>& argv) {
  std::fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("plot: fork failed");
  if (pid == 0) {
    setenv("MPLBACKEND", "Agg", 1);
    std::vector<char*> cargv;
    for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
    cargv.push_back(nullptr);
    execv(cargv[0], cargv.data());
    std::fprintf(stderr, "plot: cannot run %s\n", cargv[0]);
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw std::runtime_error("plot: waitpid failed");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void RunPlot(const PlotArgs& args) {
  Grid grid = LoadGrid(args.grid, args.budget);
  if (!std::filesystem::exists(args.db))
    throw UsageError(fmt::format("{}: no such database (run the grid first: psl-harness run {} --db {})", args.db,
                                 args.grid, args.db));
  std::string script = std::string(PSL_SOURCE_DIR) + "/plots/make_figures.py";
  std::string out = args.out.empty() ? "results/figures/" + grid.name : args.out;
  std::vector<std::string> argv = {Python(), script, "--db", args.db, "--experiment", grid.name,
                                   "--budget", grid.budget_name, "--out", out,
                                   "--reps", std::to_string(args.reps), "--paper"};
  for (const PaperTable& t : PaperTablesForGrid(DefaultPaperDir(), grid.name)) argv.push_back(t.path);
  int rc = RunChild(argv);
  if (rc == 2) throw UsageError("plot: nothing to plot (see the message above)");
  if (rc != 0) throw std::runtime_error(fmt::format("plot: {} exited with status {}", script, rc));
  std::printf("plot: figures in %s/\n", out.c_str());
}

}  // namespace

void AddPlotCommand(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "figures for GRID (PNG + PDF): success curves, IQM/mean with bootstrap CIs, profiles, ablation sweeps");
  cmd->add_option("grid", args->grid, "grid file, e.g. experiments/noise_ablation.yaml")->required();
  cmd->add_option("--db", args->db, "SQLite store")->capture_default_str();
  cmd->add_option("--out", args->out, "output directory (default: results/figures/<grid name>)");
  cmd->add_option("--budget", args->budget, "the budget the grid ran at (default: the grid's own)");
  cmd->add_option("--reps", args->reps, "bootstrap resamples for the aggregate CIs")->capture_default_str()
      ->check(CLI::Range(100, 1000000));
  cmd->callback([args] { RunPlot(*args); });
}

}  // namespace harness::cli

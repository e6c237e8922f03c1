// `psl-harness plot GRID`: runs plots/make_figures.py (matplotlib, /usr/bin/python3) on the grid's stored
// results and writes PNG and PDF figures: learning curves, aggregates, performance profiles, ablation sweeps.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "harness/cli/cli.h"
#include "harness/grid/grid.h"
#include "harness/report/paper.h"
#include "harness/run/child_process.h"
#include "methods/method.h"

namespace harness::cli {
namespace {

struct PlotArgs {
  std::string grid;
  std::string db = "results/psl.db";
  std::string out;  // default results/figures/<grid name>
  std::optional<std::string> budget;
  int reps = 50000;
};

// `text` in a temporary file that lives as long as this object.
class TempFile {
 public:
  TempFile(const std::string& stem, const std::string& text) {
    std::string pattern = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
    int fd = mkstemp(pattern.data());
    if (fd < 0) throw std::runtime_error("plot: cannot create a temporary file in " + pattern);
    path_ = pattern;
    bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    close(fd);
    if (!ok) throw std::runtime_error("plot: cannot write " + path_);
  }
  ~TempFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The grid's cell ids, one per line.
std::string CellIds(const Grid& grid) {
  std::string text;
  for (const Cell& c : grid.cells) text += c.id + "\n";
  return text;
}

// {"method": {"key": default}} for the keys added later (ParamSpec::added_later), which a stored config leaves out
// at their default: the script fills them in, so that an arm at the default and one off it read as one axis.
std::string AddedLaterDefaults(const Grid& grid) {
  nlohmann::json out = nlohmann::json::object();
  for (const Cell& c : grid.cells) {
    const methods::MethodInfo* info = methods::FindMethod(c.method);
    if (!info || out.contains(c.method)) continue;
    out[c.method] = nlohmann::json::object();
    for (const ParamSpec& spec : info->params)
      if (spec.added_later)
        out[c.method][spec.name] = ParamValueToJson(spec.default_value);
  }
  return out.dump();
}

void RunPlot(const PlotArgs& args) {
  Grid grid = LoadGrid(args.grid, args.budget);
  if (!std::filesystem::exists(args.db))
    throw UsageError(fmt::format("{}: no such database (run the grid first: psl-harness run {} --db {})", args.db,
                                 args.grid, args.db));
  std::string script = std::string(PSL_SOURCE_DIR) + "/plots/make_figures.py";
  std::string out = args.out.empty() ? "results/figures/" + grid.name : args.out;
  // Only the grid's current cells: cells an earlier version of the file registered under the same name stay
  // in the store (with their results) but must not be mixed into today's figures.
  const TempFile ids("psl-plot-cells", CellIds(grid));
  const TempFile defaults("psl-plot-defaults", AddedLaterDefaults(grid));
  std::vector<std::string> argv = {PythonInterpreter(), script, "--db", args.db, "--experiment", grid.name,
                                   "--budget", grid.budget_name, "--out", out, "--cells", ids.path(),
                                   "--defaults", defaults.path(),
                                   "--reps", std::to_string(args.reps), "--paper"};
  for (const PaperTable& t : PaperTablesForGrid(DefaultPaperDir(), grid.name)) argv.push_back(t.path);
  int rc = RunChild(argv, {{"MPLBACKEND", "Agg"}});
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

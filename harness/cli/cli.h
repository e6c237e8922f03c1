// The psl-harness CLI is a list of subcommands; each lives in its own harness/cli/<name>.cc (the benches in
// harness/bench/) and adds itself to the CLI11 app. A subcommand's callback throws harness::UsageError
// (harness/api/errors.h, exit 2) for bad input and any other exception for internal failures (exit 1); main()
// turns them into one clear line on stderr.
#pragma once

#include <string>
#include <vector>

#include "harness/api/errors.h"
#include "harness/report/table.h"

namespace CLI {
class App;
}

namespace harness {

// A subcommand that has already printed what happened and wants a specific exit code (e.g. `run` with failed
// cells exits 1, `run --expect-none` with cells to run exits 3, a stopped run 130). main() returns `code`.
struct CommandExit {
  int code = 0;
};

namespace cli {
void AddRunCommand(CLI::App& app);       // run GRID            (run.cc)
void AddWorkerCommand(CLI::App& app);    // worker (internal)   (run.cc)
void AddStatusCommand(CLI::App& app);    // status [GRID]       (status.cc)
void AddCollectCommand(CLI::App& app);   // collect GRID        (collect.cc)
void AddListCommand(CLI::App& app);      // list tasks|methods  (list.cc)
void AddParamsCommand(CLI::App& app);    // params METHOD       (list.cc)
void AddExportCommand(CLI::App& app);    // export              (export.cc)
void AddImportCommand(CLI::App& app);    // import DIR          (import.cc)
void AddTableCommand(CLI::App& app);     // table GRID          (table.cc)
void AddPlotCommand(CLI::App& app);      // plot GRID           (plot.cc)
void AddRenderCommand(CLI::App& app);    // render --task       (render.cc)
void AddVideoCommand(CLI::App& app);     // video CELL          (video.cc)
void AddRolloutsCommand(CLI::App& app);  // rollouts GRID       (rollouts.cc)

// The table of `grid` from the store at `db` (none yet: no results) beside the paper's numbers: `paper_files`, or
// the files of `paper_dir` whose '# grids:' line names the grid (table.cc; rollouts uses its rows too).
ResultTable TableFromStore(const Grid& grid, const std::string& db, const std::vector<std::string>& paper_files,
                           const std::string& paper_dir);
}  // namespace cli

}  // namespace harness

// The psl-harness CLI is a list of subcommands; each lives in its own harness/cli_<name>.cc and adds itself
// to the CLI11 app here. A subcommand's callback throws harness::UsageError (exit 2) for bad input and any
// other exception for internal failures (exit 1); main() turns them into one clear line on stderr.
#pragma once

#include <stdexcept>
#include <string>

namespace CLI {
class App;
}

namespace harness {

// Bad user input (grid file, key, value, flag): printed as is, exit code 2, nothing written to the store.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A subcommand that has already printed what happened and wants a specific exit code (e.g. `run` with failed
// cells exits 1, `run --expect-none` with cells to run exits 3, a stopped run 130). main() returns `code`.
struct CommandExit {
  int code = 0;
};

namespace cli {
void AddRunCommand(CLI::App& app);       // run GRID            (cli_run.cc)
void AddWorkerCommand(CLI::App& app);    // worker (internal)   (cli_run.cc)
void AddStatusCommand(CLI::App& app);    // status [GRID]       (cli_status.cc)
void AddListCommand(CLI::App& app);      // list tasks|methods  (cli_list.cc)
void AddParamsCommand(CLI::App& app);    // params METHOD       (cli_list.cc)
void AddExportCommand(CLI::App& app);    // export              (cli_export.cc)
void AddTableCommand(CLI::App& app);     // table GRID          (cli_table.cc)
void AddPlotCommand(CLI::App& app);      // plot GRID           (cli_plot.cc)
void AddRenderCommand(CLI::App& app);    // render --task       (cli_render.cc)
// `bench` subcommands; each takes --json.
void AddBenchEnvCommand(CLI::App& bench);    // bench env   (cli_bench_env.cc)
void AddBenchPoseCommand(CLI::App& bench);   // bench pose  (cli_bench_pose.cc)
void AddBenchPlanCommand(CLI::App& bench);   // bench plan  (cli_bench_plan.cc)
void AddBenchLearnCommand(CLI::App& bench);  // bench learn (cli_bench_learn.cc)
}  // namespace cli

}  // namespace harness

// psl-harness: the command-line entry point. Each subcommand lives in harness/cli_<name>.cc.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "harness/bench/bench.h"
#include "harness/cli/cli.h"

int main(int argc, char** argv) {
  CLI::App app{"psl-harness: run Plan-Seq-Learn experiment grids on MuJoCo and collect results in SQLite"};
  app.require_subcommand(1);
  harness::cli::AddRunCommand(app);
  harness::cli::AddWorkerCommand(app);
  harness::cli::AddStatusCommand(app);
  harness::cli::AddCollectCommand(app);
  harness::cli::AddListCommand(app);
  harness::cli::AddParamsCommand(app);
  harness::cli::AddExportCommand(app);
  harness::cli::AddImportCommand(app);
  harness::cli::AddTableCommand(app);
  harness::cli::AddPlotCommand(app);
  harness::cli::AddRenderCommand(app);
  harness::cli::AddVideoCommand(app);
  harness::cli::AddRolloutsCommand(app);
  CLI::App* bench = app.add_subcommand("bench", "speed and accuracy benchmarks (each takes --json)");
  bench->require_subcommand(1);
  harness::cli::AddBenchEnvCommand(*bench);
  harness::cli::AddBenchPoseCommand(*bench);
  harness::cli::AddBenchPlanCommand(*bench);
  harness::cli::AddBenchLearnCommand(*bench);
  harness::cli::AddBenchSeqCommand(*bench);
  harness::cli::AddBenchAllCommand(*bench);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const harness::CommandExit& e) {
    return e.code;
  } catch (const harness::UsageError& e) {
    std::fprintf(stderr, "psl-harness: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "psl-harness: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

// PLACEHOLDER until its owner lands it: registers nothing. Must be replaced before the issue closes.
#include "harness/cli.h"

namespace harness::cli {
void AddBenchLearnCommand(CLI::App&) {}
}  // namespace harness::cli

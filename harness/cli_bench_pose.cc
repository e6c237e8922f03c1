// PLACEHOLDER until its owner lands it: registers nothing. Must be replaced before the issue closes.
#include "harness/cli.h"

namespace harness::cli {
void AddBenchPoseCommand(CLI::App&) {}
}  // namespace harness::cli

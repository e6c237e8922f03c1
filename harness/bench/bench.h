// The `psl-harness bench` subcommands (each takes --json). The benches are the one part of the harness allowed to
// reach into method internals (planners, pose sources, the learner): they time and measure those parts directly.
#pragma once

#include <vector>

namespace CLI {
class App;
}

namespace harness::cli {
void AddBenchEnvCommand(CLI::App& bench);    // bench env   (env.cc)
void AddBenchPoseCommand(CLI::App& bench);   // bench pose  (pose.cc)
void AddBenchPlanCommand(CLI::App& bench);   // bench plan  (plan.cc)
void AddBenchLearnCommand(CLI::App& bench);  // bench learn (learn.cc)
void AddBenchSeqCommand(CLI::App& bench);    // bench seq   (seq.cc)
void AddBenchAllCommand(CLI::App& bench);    // bench all   (all.cc): the others as child processes

// The q-quantile (0..1) of v by linear interpolation between order statistics; NaN when v is empty (plan.cc).
double Quantile(std::vector<double> v, double q);
}  // namespace harness::cli

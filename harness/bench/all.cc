// `psl-harness bench all [--json] [--quick] [--no-peer]`: every speed figure the performance work is judged by
// (methods/rl/README.md "The update", envs/robosuite/README.md physics cost, methods/seq/README.md "Cost",
// harness/README.md "Benchmarks"), in
// one command, so the next reader compares like with like on their machine. Each figure comes from the bench
// subcommand that owns it, run as a child process of this binary with --json (a crash or a missing PyTorch in one
// bench is reported and the others still run); this file only chooses the arguments and collects the answers.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>
#include <sys/wait.h>

#include "harness/bench/bench.h"
#include "harness/cli/cli.h"
#include "harness/run/worker.h"

namespace harness::cli {
namespace {

struct AllBenchArgs {
  bool json = false;
  bool quick = false;    // smaller counts: a check that everything runs, not numbers to report
  bool no_peer = false;  // skip the PyTorch reference (needs /usr/bin/python3 with python3-torch)
};

// One bench run: the name it is stored under and the subcommand's arguments.
struct BenchStep {
  std::string name;
  std::vector<std::string> args;
};

struct StepResult {
  int exit_code = -1;
  double wall_s = 0;
  nlohmann::json output;  // the child's JSON, or null when it printed none
  std::string error;
};

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

StepResult RunChild(const std::string& self, const std::vector<std::string>& args) {
  std::string command = ShellQuote(self) + " bench";
  for (const std::string& a : args) command += " " + ShellQuote(a);
  const auto t0 = std::chrono::steady_clock::now();
  StepResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    r.error = "popen failed";
    return r;
  }
  std::string text;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) text.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.output = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (r.output.is_discarded()) {
    r.output = nullptr;
    r.error = "no JSON on stdout (see the bench's stderr above)";
  } else if (r.exit_code != 0) {
    r.error = fmt::format("exit code {}", r.exit_code);
  }
  return r;
}

std::vector<BenchStep> Steps(const AllBenchArgs& a) {
  const std::string plan_queries = a.quick ? "10" : "200";
  const std::string pose_resets = a.quick ? "5" : "50";
  const std::string env_steps = a.quick ? "200" : "2000";
  std::vector<std::string> state = {"learn", "--no-pixel", "--batches", "256", "--threads", "1", "--json"};
  std::vector<std::string> pixel = {"learn", "--no-state", "--batches", "128", "--threads", "2", "--json"};
  for (auto* v : {&state, &pixel}) {
    if (!a.no_peer) v->insert(v->end(), {"--peer", "--peer-rounds", a.quick ? "1" : "3", "--peer-seconds", a.quick ? "1" : "8"});
    else if (a.quick) v->insert(v->end(), {"--state-updates", "20", "--pixel-updates", "2"});  // counts of the plain bench
  }
  std::vector<BenchStep> steps = {{"learn_state", state}, {"learn_pixel", pixel}};
  for (const char* task : {"RS-Lift", "RS-Can", "RS-NutAssembly"})
    steps.push_back({fmt::format("env_{}", task), {"env", "--task", task, "--steps", env_steps, "--json"}});
  steps.push_back({"plan_RS-Can", {"plan", "--task", "RS-Can", "--queries", plan_queries, "--json"}});
  steps.push_back({"pose_RS-Can", {"pose", "--task", "RS-Can", "--resets", pose_resets, "--json"}});
  steps.push_back({"seq", {"seq", "--task", "RS-CanBread", "--task", "RS-Can", "--episodes", a.quick ? "1" : "5", "--json"}});
  return steps;
}

// A value at a JSON pointer, as text ("-" when absent).
std::string At(const nlohmann::json& j, const std::string& pointer, const char* format = "{:.3g}") {
  if (j.is_null()) return "-";
  const nlohmann::json::json_pointer p(pointer);
  if (!j.contains(p)) return "-";
  const nlohmann::json& v = j.at(p);
  if (v.is_number()) {
    const double x = v.get<double>();
    return std::abs(x) >= 1000 ? fmt::format("{:.0f}", x) : fmt::format(fmt::runtime(format), x);
  }
  return v.dump();
}

// The figures of issue 14's table, one line each: what, value, from which step.
void PrintSummary(const nlohmann::json& runs) {
  struct Row {
    const char* what;
    const char* step;
    std::vector<const char*> pointers;  // the first one present is shown (with --peer the bench reports medians)
  };
  const Row rows[] = {
      {"DrQ-v2 state update/s, hidden 256, batch 256, 1 thread (ours)", "learn_state",
       {"/peer/0/ours_median_updates_per_s", "/variants/0/by_batch/0/updates_per_s"}},
      {"  same, PyTorch (median of rounds)", "learn_state", {"/peer/0/pytorch_median_updates_per_s"}},
      {"  same, ratio of medians (ours / PyTorch)", "learn_state", {"/peer/0/ratio_of_medians"}},
      {"DrQ-v2 pixel update/s, 84x84x3 stack 3, batch 128, 2 threads (ours)", "learn_pixel",
       {"/peer/0/ours_median_updates_per_s", "/variants/0/by_batch/0/updates_per_s"}},
      {"  same, PyTorch (median of rounds)", "learn_pixel", {"/peer/0/pytorch_median_updates_per_s"}},
      {"  same, ratio of medians (ours / PyTorch)", "learn_pixel", {"/peer/0/ratio_of_medians"}},
      {"raw mj_step/s RS-Lift", "env_RS-Lift", {"/raw_mj_steps_per_s"}},
      {"raw mj_step/s RS-Can", "env_RS-Can", {"/raw_mj_steps_per_s"}},
      {"raw mj_step/s RS-NutAssembly", "env_RS-NutAssembly", {"/raw_mj_steps_per_s"}},
      {"env steps/s RS-Lift", "env_RS-Lift", {"/env_steps_per_s"}},
      {"env steps/s RS-Can", "env_RS-Can", {"/env_steps_per_s"}},
      {"env steps/s RS-NutAssembly", "env_RS-NutAssembly", {"/env_steps_per_s"}},
      {"plan RS-Can (AIT*, point cloud): solved fraction", "plan_RS-Can", {"/solved_fraction"}},
      {"  collision-free fraction of solved", "plan_RS-Can", {"/collision_free_fraction"}},
      {"  median planning time, s", "plan_RS-Can", {"/plan_time_median_s"}},
      {"full Seq overhead over teleport, RS-CanBread (4 stages), CPU s per episode", "seq",
       {"/tasks/RS-CanBread/overhead_mean_s"}},
      {"full Seq overhead over teleport, RS-Can (2 stages), CPU s per episode", "seq", {"/tasks/RS-Can/overhead_mean_s"}},
  };
  for (const Row& row : rows) {
    const nlohmann::json& step = runs.contains(row.step) ? runs.at(row.step) : nlohmann::json();
    const nlohmann::json result = step.is_null() ? nlohmann::json() : step.value("result", nlohmann::json());
    std::string value = "-";
    for (const char* pointer : row.pointers)
      if (value == "-") value = At(result, pointer);
    fmt::print("{:<70} {:>10}   ({})\n", row.what, value, row.step);
  }
  const nlohmann::json& pose = runs.contains("pose_RS-Can") ? runs.at("pose_RS-Can").at("result") : nlohmann::json();
  if (pose.is_object())
    for (const nlohmann::json& o : pose.value("objects", nlohmann::json::array()))
      fmt::print("{:<70} {:>10}   (pose_RS-Can)\n", fmt::format("vision pose error RS-Can {}, median mm", o.value("object", "?")),
                 At(o, "/median_m", "{:.4f}") == "-" ? "-" : fmt::format("{:.2f}", 1e3 * o.value("median_m", 0.0)));
}

void RunAllBench(const AllBenchArgs& args) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const char* coretype = std::getenv("OPENBLAS_CORETYPE");
  nlohmann::json out = {{"code_version", CodeVersion()},
                        {"hardware_threads", std::thread::hardware_concurrency()},
                        {"openblas_coretype", coretype ? coretype : "(unset)"},
                        {"quick", args.quick},
                        {"runs", nlohmann::json::object()}};
  bool all_ok = true;
  for (const BenchStep& step : Steps(args)) {
    std::string shown = "psl-harness bench";
    for (const std::string& a : step.args) shown += " " + a;
    std::fprintf(stderr, "bench all: %s\n", shown.c_str());
    const StepResult r = RunChild(self, step.args);
    all_ok = all_ok && r.error.empty();
    if (!r.error.empty()) std::fprintf(stderr, "bench all: %s failed: %s\n", step.name.c_str(), r.error.c_str());
    out["runs"][step.name] = {{"command", shown}, {"exit_code", r.exit_code}, {"wall_s", r.wall_s},
                              {"error", r.error}, {"result", r.output}};
  }
  if (args.json) fmt::print("{}\n", out.dump(2));
  else PrintSummary(out["runs"]);
  if (!all_ok) {
    std::fprintf(stderr, "bench all: at least one bench failed (named above)\n");
    throw CommandExit{1};
  }
}

}  // namespace

void AddBenchAllCommand(CLI::App& bench) {
  auto args = std::make_shared<AllBenchArgs>();
  CLI::App* cmd = bench.add_subcommand("all", "every speed figure at once (learn with the PyTorch peer, env, plan, pose, seq)");
  cmd->add_flag("--json", args->json, "print one JSON object: each bench's command, exit code, wall time and JSON");
  cmd->add_flag("--quick", args->quick, "small counts: checks that every bench runs (numbers not for reporting)");
  cmd->add_flag("--no-peer", args->no_peer, "skip the PyTorch reference (needs /usr/bin/python3 with python3-torch)");
  cmd->callback([args] { RunAllBench(*args); });
}

}  // namespace harness::cli

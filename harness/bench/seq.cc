// `psl-harness bench seq [--task T ...] [--episodes N] [--json]`: what the Sequencing Module costs per training
// episode, part by part. Each episode: Sequencer::Reset(seed), then zero actions (fingers open) to the task's
// horizon, as a learner's episode of the same length; every stage ends by its timeout, so a 4-stage task makes
// 4 stage transitions (grasp region, place region per object). Two settings run on the same seeds:
// the baseline (seq.pose oracle, seq.motion_plan false, seq.exec teleport: the official training setting) and the
// full module (by default vision, motion planning on the point cloud, tracked execution: the paper's). Per part
// (methods/seq/seq_times.h) the mean and median CPU seconds per episode (CLOCK_PROCESS_CPUTIME_ID: on a shared machine wall
// time mostly measures the others' load; "total_wall" is the episode's wall time); "caller_steps" is the env
// stepping of the caller's actions (the same work in both); the overhead is the full module's mean episode CPU
// time minus the baseline's. Also the fraction of stage moves that reached their target, so that speed is not bought with
// failures.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "harness/api/errors.h"
#include "harness/bench/bench.h"
#include "methods/seq/sequencer.h"

namespace harness::cli {
namespace {

namespace seq = methods::seq;

struct SeqBenchArgs {
  std::vector<std::string> tasks = {"RS-CanBread", "RS-Can"};
  int episodes = 10;
  std::string pose = "vision";
  std::string exec = "track";
  std::string collision = "pointcloud";
  bool motion_plan = true;
  double plan_time = seq::SeqConfig{}.plan_time;
  bool json = false;
};

// Per-episode seconds of each part, one vector per part name.
using PartSeconds = std::map<std::string, std::vector<double>>;

void AddEpisode(const seq::SeqTimes& t, double total_s, double wall_s, PartSeconds* parts) {
  const double condition = t.condition_s, stages = t.StageTotal();
  (*parts)["render"].push_back(t.render_s);
  (*parts)["estimate"].push_back(t.estimate_s);
  (*parts)["checker"].push_back(t.checker_s);
  (*parts)["ik"].push_back(t.ik_s);
  (*parts)["plan"].push_back(t.plan_s);
  (*parts)["exec"].push_back(t.exec_s);
  (*parts)["reference"].push_back(t.reference_s);
  (*parts)["stage_other"].push_back(t.stage_other_s);
  (*parts)["condition"].push_back(condition);
  (*parts)["caller_steps"].push_back(total_s - stages - condition);
  (*parts)["total"].push_back(total_s);
  (*parts)["total_wall"].push_back(wall_s);
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Runs `episodes` episodes of `config` on `task` (seeds 0..N-1) and summarises them.
nlohmann::json RunSetting(const std::string& task, const seq::SeqConfig& config, int episodes) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv(task);
  seq::Sequencer sequencer(env.get(), seq::GroundPlanExact(env->task()), config);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(env->task().action_dim);
  zero[zero.size() - 1] = -1;  // keep the fingers open
  PartSeconds parts;
  int moves = 0, reached = 0, steps = 0;
  for (int e = 0; e < episodes; ++e) {
    sequencer.ClearTimes();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = seq::CpuSeconds();
    sequencer.Reset(static_cast<uint64_t>(e));
    int k = 0;
    for (; k < env->task().horizon; ++k)
      if (sequencer.Step(zero).terminated) break;
    AddEpisode(sequencer.times(), seq::CpuSeconds() - c0,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), &parts);
    steps += k;
    moves += sequencer.stage() + 1;  // the stages begun: each had one move
    for (const seq::StageStats& st : sequencer.stats()) reached += st.reached;
  }
  nlohmann::json per_part = nlohmann::json::object();
  for (const auto& [name, v] : parts) per_part[name] = {{"mean_s", Mean(v)}, {"median_s", Quantile(v, 0.5)}};
  return {{"stages", sequencer.num_stages()}, {"caller_steps_per_episode", static_cast<double>(steps) / episodes},
          {"reached_fraction", moves ? static_cast<double>(reached) / moves : 0.0}, {"parts", per_part}};
}

seq::SeqConfig FullConfig(const SeqBenchArgs& args) {
  seq::SeqConfig c;
  c.pose = harness::ParseByName(seq::kPoseSourceNames, args.pose, "--pose");
  c.exec = harness::ParseByName(seq::kExecNames, args.exec, "--exec");
  c.collision = harness::ParseByName(seq::kCollisionNames, args.collision, "--collision");
  c.motion_plan = args.motion_plan;
  c.plan_time = args.plan_time;
  return c;
}

seq::SeqConfig BaselineConfig() {
  seq::SeqConfig c;
  c.pose = seq::PoseSource::kOracle;
  c.exec = seq::Exec::kTeleport;
  c.motion_plan = false;
  return c;
}

void PrintTask(const std::string& task, const nlohmann::json& r) {
  fmt::print("{}: {} stages, {} caller steps per episode, {} episodes\n", task, r["full"]["stages"].get<int>(),
             r["full"]["caller_steps_per_episode"].get<double>(), r["episodes"].get<int>());
  fmt::print("  {:<14} {:>12} {:>12} {:>12} {:>12}   (CPU s per episode)\n", "part", "base mean", "base median",
             "full mean", "full median");
  for (const auto& [name, v] : r["full"]["parts"].items()) {
    const nlohmann::json& b = r["baseline"]["parts"][name];
    fmt::print("  {:<14} {:>12.4f} {:>12.4f} {:>12.4f} {:>12.4f}\n", name, b["mean_s"].get<double>(),
               b["median_s"].get<double>(), v["mean_s"].get<double>(), v["median_s"].get<double>());
  }
  fmt::print("  overhead of the full module over the baseline: {:.3f} CPU s per episode (mean), {:.3f} s (median)\n",
             r["overhead_mean_s"].get<double>(), r["overhead_median_s"].get<double>());
  fmt::print("  stage moves that reached their target: baseline {:.3f}, full {:.3f}\n",
             r["baseline"]["reached_fraction"].get<double>(), r["full"]["reached_fraction"].get<double>());
}

void RunSeqBench(const SeqBenchArgs& args) {
  if (args.episodes < 1) throw UsageError("bench seq: --episodes must be >= 1");
  for (const std::string& task : args.tasks)
    if (!envs::HasTask(task)) throw UsageError(fmt::format("bench seq: unknown task '{}'", task));
  const seq::SeqConfig full = FullConfig(args);
  nlohmann::json out = {{"episodes", args.episodes}, {"pose", args.pose}, {"exec", args.exec},
                        {"collision", args.collision}, {"motion_plan", args.motion_plan},
                        {"plan_time_s", args.plan_time}, {"tasks", nlohmann::json::object()}};
  for (const std::string& task : args.tasks) {
    nlohmann::json r = {{"episodes", args.episodes}};
    r["baseline"] = RunSetting(task, BaselineConfig(), args.episodes);
    r["full"] = RunSetting(task, full, args.episodes);
    r["overhead_mean_s"] = r["full"]["parts"]["total"]["mean_s"].get<double>() -
                           r["baseline"]["parts"]["total"]["mean_s"].get<double>();
    r["overhead_median_s"] = r["full"]["parts"]["total"]["median_s"].get<double>() -
                             r["baseline"]["parts"]["total"]["median_s"].get<double>();
    if (!args.json) PrintTask(task, r);
    out["tasks"][task] = r;
  }
  if (args.json) fmt::print("{}\n", out.dump(2));
}

}  // namespace

void AddBenchSeqCommand(CLI::App& bench) {
  auto args = std::make_shared<SeqBenchArgs>();
  CLI::App* cmd = bench.add_subcommand("seq", "the Sequencing Module's cost per episode, part by part, vs teleport");
  cmd->add_option("--task", args->tasks, "tasks (repeatable)")->capture_default_str();
  cmd->add_option("--episodes", args->episodes, "episodes per setting (seeds 0..N-1)")->capture_default_str();
  cmd->add_option("--pose", args->pose, "seq.pose of the full setting")
      ->check(CLI::IsMember({"oracle", "vision"}))->capture_default_str();
  cmd->add_option("--exec", args->exec, "seq.exec of the full setting")
      ->check(CLI::IsMember({"teleport", "track"}))->capture_default_str();
  cmd->add_option("--collision", args->collision, "seq.collision of the full setting")
      ->check(CLI::IsMember({"pointcloud", "sim"}))->capture_default_str();
  cmd->add_option("--motion-plan", args->motion_plan, "seq.motion_plan of the full setting")->capture_default_str();
  cmd->add_option("--plan-time", args->plan_time, "seq.plan_time of the full setting, s")->capture_default_str();
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->callback([args] { RunSeqBench(*args); });
}

}  // namespace harness::cli

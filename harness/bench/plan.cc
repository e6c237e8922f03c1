// `psl-harness bench plan --task T [--queries N] [--json]`: Seq's joint-space planner on random queries in the
// task's scene. Each query: reset (seed i), draw start and goal uniformly in the joint limits until both have
// 1 cm clearance under MuJoCo's collision model, put the arm at the start, (pointcloud) render the views and build
// the robot-free cloud, plan, then check every returned path densely (0.002 rad steps) with MuJoCo's own
// collision model (no margin). Reports solved fraction, failure reasons, median / p95 planning time and the
// fraction of returned paths that are collision-free.
// `--sequencer --seeds N`: runs the Sequencer alone (zero actions, so every stage ends by timeout) and reports
// how often each stage's target was reached and how far the first grasp stage's object moved sideways during its move.
// `--grasp-script` replaces stage 0's zero actions (when it is a grasp) by a fixed close-then-lift script and reports
// how often its grasp condition then held: whether the move leaves the object where a policy can grasp it.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "envs/registry.h"
#include "harness/api/errors.h"
#include "harness/bench/bench.h"
#include "methods/planning/joint_planner.h"
#include "methods/planning/sim_checker.h"
#include "methods/seq/motion.h"
#include "methods/seq/pose_source.h"
#include "methods/seq/sequencer.h"

namespace harness::cli {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos)), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}


namespace {

struct PlanBenchArgs {
  std::string task;
  int queries = 200;
  std::string planner = "aitstar";
  std::string collision = "pointcloud";
  double time_s = 1.0;
  bool sequencer = false;
  int seeds = 50;
  std::string pose = "vision";
  std::string exec = "track";
  bool grasp_script = false;
  bool json = false;
};

// --grasp-script: close the fingers for this many env steps, then lift (action z +kLiftAction) for at most
// kLiftSteps more, holding them closed.
constexpr int kCloseSteps = 8;
constexpr int kLiftSteps = 16;
constexpr double kLiftAction = 0.4;

// A configuration inside the limits with `clearance` under MuJoCo's collision model.
Eigen::VectorXd SampleClear(const planning::JointLimits& limits, const planning::CollisionChecker& clear,
                            std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int attempt = 0; attempt < 100000; ++attempt) {
    Eigen::VectorXd q(limits.lower.size());
    for (int i = 0; i < q.size(); ++i) q[i] = limits.lower[i] + u(*rng) * (limits.upper[i] - limits.lower[i]);
    if (clear.IsValid(q)) return q;
  }
  throw std::runtime_error("bench plan: found no collision-free configuration in 100000 draws");
}

// The seq.* config the flags name (the rest at their defaults).
methods::seq::SeqConfig SeqConfigOf(const PlanBenchArgs& args) {
  namespace seq = methods::seq;
  seq::SeqConfig config;
  config.pose = harness::ParseByName(seq::kPoseSourceNames, args.pose, "--pose");
  config.exec = harness::ParseByName(seq::kExecNames, args.exec, "--exec");
  config.planner = harness::ParseByName(planning::kPlannerNames, args.planner, "--planner");
  config.collision = harness::ParseByName(seq::kCollisionNames, args.collision, "--collision");
  config.plan_time = args.time_s;
  return config;
}

nlohmann::json RunQueries(const PlanBenchArgs& args) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv(args.task);
  const methods::seq::SeqConfig config = SeqConfigOf(args);
  methods::seq::ArmMotion motion(env.get(), config, 1);
  std::mt19937_64 rng(2024);
  std::map<std::string, int> status;
  std::vector<double> times;
  int solved = 0, clean = 0;
  for (int i = 0; i < args.queries; ++i) {
    env->Reset(static_cast<uint64_t>(i));
    planning::SimCheckerConfig clearance;
    clearance.margin_m = 0.01;
    const planning::SimChecker clear(motion.robot(), env->data(), clearance);
    const Eigen::VectorXd start = SampleClear(motion.limits(), clear, &rng);
    const Eigen::VectorXd goal = SampleClear(motion.limits(), clear, &rng);
    env->TeleportArm(start);
    methods::seq::SceneSnapshot snap;
    if (config.collision == methods::seq::Collision::kPointcloud)
      snap = methods::seq::VisionSnapshot(*env, methods::seq::VisionViews{});
    methods::seq::MotionContext context;
    context.cloud = &snap.cloud;
    const std::unique_ptr<planning::CollisionChecker> checker = motion.MakeChecker(context);
    planning::JointPlannerConfig pc;
    pc.planner = config.planner;
    pc.time_s = args.time_s;
    const planning::JointPath path = planning::PlanJointPath(*checker, motion.limits(), start, goal, pc);
    ++status[planning::AsString(path.status)];
    times.push_back(path.plan_time_s);
    if (path.status != planning::PlanStatus::kSolved) continue;
    ++solved;
    const planning::SimChecker truth(motion.robot(), env->data());
    bool ok = true;
    for (size_t k = 1; k < path.waypoints.size() && ok; ++k)
      ok = planning::SegmentIsValid(truth, path.waypoints[k - 1], path.waypoints[k], 0.002);
    clean += ok;
  }
  return {{"task", args.task}, {"queries", args.queries}, {"planner", args.planner}, {"collision", args.collision},
          {"time_budget_s", args.time_s}, {"solved_fraction", static_cast<double>(solved) / args.queries},
          {"status", status}, {"plan_time_median_s", Quantile(times, 0.5)}, {"plan_time_p95_s", Quantile(times, 0.95)},
          {"collision_free_fraction", solved ? static_cast<double>(clean) / solved : std::nan("")}};
}

nlohmann::json RunSequencer(const PlanBenchArgs& args) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv(args.task);
  methods::seq::Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), SeqConfigOf(args));
  std::vector<int> reached(seq.num_stages(), 0);
  std::map<std::string, int> failures;
  std::vector<double> errors;
  int all = 0;
  const bool first_is_grasp = seq.plan()[0].condition == methods::seq::Condition::kGrasp;
  std::vector<double> moved;
  int scripted_grasps = 0;
  int scripted_grasp_steps = 0;  // env steps the script's successful grasps took, summed
  for (int s = 0; s < args.seeds; ++s) {
    seq.Reset(static_cast<uint64_t>(s));
    if (std::isfinite(seq.stats()[0].object_moved_m)) moved.push_back(seq.stats()[0].object_moved_m);
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(env->task().action_dim);
    zero[zero.size() - 1] = -1;  // keep the fingers open
    if (args.grasp_script && first_is_grasp) {
      Eigen::VectorXd close = Eigen::VectorXd::Zero(env->task().action_dim);
      close[close.size() - 1] = 1;
      Eigen::VectorXd lift = close;
      lift[2] = kLiftAction;  // z in every controller's action (OSC pose, mocap xyz)
      for (int k = 0; k < kCloseSteps + kLiftSteps && seq.stage() == 0; ++k)
        if (seq.Step(k < kCloseSteps ? close : lift).terminated) break;
      scripted_grasps += seq.stats()[0].condition_met;
      if (seq.stats()[0].condition_met) scripted_grasp_steps += seq.stats()[0].steps;
    }
    while (seq.stage() + 1 < seq.num_stages()) {
      const envs::StepResult r = seq.Step(zero);
      if (r.terminated) break;
    }
    bool every = true;
    for (int k = 0; k < seq.num_stages(); ++k) {
      const methods::seq::StageStats& st = seq.stats()[k];
      reached[k] += st.reached;
      every = every && st.reached;
      if (!st.failure.empty()) ++failures[st.failure];
      if (std::isfinite(st.reach_error_m)) errors.push_back(st.reach_error_m);
    }
    all += every;
  }
  nlohmann::json stages = nlohmann::json::array();
  for (int k = 0; k < seq.num_stages(); ++k)
    stages.push_back({{"label", seq.plan()[k].label}, {"reached_fraction", static_cast<double>(reached[k]) / args.seeds}});
  return {{"task", args.task}, {"seeds", args.seeds}, {"pose", args.pose}, {"exec", args.exec}, {"planner", args.planner},
          {"collision", args.collision}, {"stages", stages}, {"all_reached_fraction", static_cast<double>(all) / args.seeds},
          {"failures", failures}, {"reach_error_median_m", Quantile(errors, 0.5)}, {"reach_error_p95_m", Quantile(errors, 0.95)},
          {"grasp_object_moved_median_m", moved.empty() ? nlohmann::json() : nlohmann::json(Quantile(moved, 0.5))},
          {"grasp_object_moved_p95_m", moved.empty() ? nlohmann::json() : nlohmann::json(Quantile(moved, 0.95))},
          {"grasp_script_fraction", args.grasp_script && first_is_grasp
                                        ? nlohmann::json(static_cast<double>(scripted_grasps) / args.seeds)
                                        : nlohmann::json()},
          {"grasp_script_steps_mean", scripted_grasps > 0
                                          ? nlohmann::json(static_cast<double>(scripted_grasp_steps) / scripted_grasps)
                                          : nlohmann::json()}};
}

void RunPlanBench(const PlanBenchArgs& args) {
  if (!envs::HasTask(args.task)) throw UsageError(fmt::format("bench plan: unknown task '{}'", args.task));
  if (args.queries < 1 || args.seeds < 1) throw UsageError("bench plan: --queries and --seeds must be >= 1");
  const nlohmann::json out = args.sequencer ? RunSequencer(args) : RunQueries(args);
  if (args.json) {
    fmt::print("{}\n", out.dump(2));
    return;
  }
  for (const auto& [key, value] : out.items()) fmt::print("{:<26} {}\n", key, value.dump());
}

}  // namespace

void AddBenchPlanCommand(CLI::App& bench) {
  auto args = std::make_shared<PlanBenchArgs>();
  CLI::App* cmd = bench.add_subcommand("plan", "joint-space planning on random queries (or the Sequencer alone)");
  cmd->add_option("--task", args->task, "task name (psl-harness list tasks)")->required();
  cmd->add_option("--queries", args->queries, "random start/goal queries")->capture_default_str();
  cmd->add_option("--planner", args->planner, "aitstar | rrtconnect")
      ->check(CLI::IsMember({"aitstar", "rrtconnect"}))->capture_default_str();
  cmd->add_option("--collision", args->collision, "pointcloud | sim")
      ->check(CLI::IsMember({"pointcloud", "sim"}))->capture_default_str();
  cmd->add_option("--time", args->time_s, "planner budget per query, s")->capture_default_str();
  cmd->add_flag("--sequencer", args->sequencer, "run the Sequencer alone instead of random queries");
  cmd->add_option("--seeds", args->seeds, "episodes for --sequencer")->capture_default_str();
  cmd->add_option("--pose", args->pose, "seq.pose for --sequencer")->check(CLI::IsMember({"oracle", "vision"}))->capture_default_str();
  cmd->add_option("--exec", args->exec, "seq.exec for --sequencer")->check(CLI::IsMember({"teleport", "track"}))->capture_default_str();
  cmd->add_flag("--grasp-script", args->grasp_script,
                "--sequencer: a close-then-lift script in stage 0 (a grasp); reports how often the grasp condition held");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->callback([args] { RunPlanBench(*args); });
}

}  // namespace harness::cli

#include "methods/random/random_method.h"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <thread>

#include "methods/evaluation.h"

namespace methods {
namespace {

// Progress that survives a restart. The policy has no state, so a checkpoint after any episode is exact.
struct Progress {
  int64_t episodes_done = 0;     // training episodes completed
  int64_t env_steps = 0;         // training env steps completed
  int64_t evaluated_at = -1;     // training-episode count of the last stored evaluation point, -1 none
  double wall_s = 0;             // cell wall time of earlier attempts, s
};

std::filesystem::path CheckpointFile(const harness::Recorder& recorder) {
  return std::filesystem::path(recorder.CheckpointDir()) / "random_progress.txt";
}

Progress LoadProgress(const harness::Recorder& recorder) {
  Progress p;
  std::ifstream in(CheckpointFile(recorder));
  if (!in) return p;
  if (!(in >> p.episodes_done >> p.env_steps >> p.evaluated_at >> p.wall_s))
    throw std::runtime_error(fmt::format("corrupt checkpoint {}", CheckpointFile(recorder).string()));
  return p;
}

// Written to a temporary file and renamed, so a crash mid-write leaves the previous checkpoint intact.
void SaveProgress(const Progress& p, const harness::Recorder& recorder) {
  const std::filesystem::path file = CheckpointFile(recorder);
  std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << p.episodes_done << ' ' << p.env_steps << ' ' << p.evaluated_at << ' ' << fmt::format("{}", p.wall_s)
        << '\n';
    if (!out) throw std::runtime_error(fmt::format("cannot write checkpoint {}", tmp.string()));
  }
  std::filesystem::rename(tmp, file);
}

EpisodeOutcome RunRandomEpisode(envs::Env& env, uint64_t seed) {
  env.Reset(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const envs::TaskInfo& info = env.task();
  EpisodeOutcome out;
  Eigen::VectorXd action(info.action_dim);
  for (int t = 0; t < info.horizon; ++t) {
    for (int i = 0; i < action.size(); ++i) action[i] = uniform(rng);
    const envs::StepResult step = env.Step(action);
    out.ret += step.reward;
    out.length += 1;
    out.success = out.success || step.success;
    if (step.terminated || step.truncated) break;
  }
  return out;
}

// On-purpose failures for crash-isolation tests; each one is a way real cells die.
[[noreturn]] void FailOnPurpose(DebugFail how, int64_t episode) {
  fmt::print(stderr, "random: failing on purpose ({}) before training episode {}\n", harness::NameOf(kDebugFailNames, how),
             episode);
  std::fflush(stderr);
  switch (how) {
    case DebugFail::kAbort: std::abort();
    case DebugFail::kSegfault: std::raise(SIGSEGV); break;
    case DebugFail::kExit: std::_Exit(7);
    case DebugFail::kHang:
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));  // ignores stop requests on purpose
    case DebugFail::kNone:
    case DebugFail::kThrow: break;
  }
  throw std::runtime_error(fmt::format("random.debug_fail=throw before training episode {}", episode));
}

class RandomMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override;
};

void RandomMethodImpl::Run(const CellContext& ctx, harness::Recorder& recorder) {
  const RandomConfig config = RandomParamTable().Read(ctx.params);
  const auto start = std::chrono::steady_clock::now();
  Progress p = LoadProgress(recorder);
  const double earlier_wall_s = p.wall_s;
  auto wall = [&] {
    return earlier_wall_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::unique_ptr<envs::Env> env = ctx.make_env();
  std::unique_ptr<envs::Env> eval_env = ctx.make_env();
  if (ctx.replay_eval_episode) {  // `psl-harness video`: the evaluation episode alone
    Evaluate(ctx, *eval_env, RunRandomEpisode, p.episodes_done, p.env_steps, wall(), recorder);
    return;
  }
  if (p.episodes_done > 0) recorder.Metric("random.resumed_at_episode", p.episodes_done, 1);
  for (;;) {
    if (config.debug_fail != DebugFail::kNone && p.episodes_done == config.debug_fail_at)
      FailOnPurpose(config.debug_fail, p.episodes_done);
    if (IsEvalPoint(ctx.budget, p.episodes_done) && p.evaluated_at != p.episodes_done) {
      Evaluate(ctx, *eval_env, RunRandomEpisode, p.episodes_done, p.env_steps, wall(), recorder);
      p.evaluated_at = p.episodes_done;
      p.wall_s = wall();
      SaveProgress(p, recorder);
    }
    if (p.episodes_done >= ctx.budget.train_episodes) break;
    const EpisodeOutcome out = RunRandomEpisode(*env, TrainEpisodeSeed(ctx.seed, p.episodes_done));
    recorder.Episode({"train", p.episodes_done, 0, out.success, out.ret, out.length, out.stages_completed});
    recorder.Heartbeat();
    p.episodes_done += 1;
    p.env_steps += out.length;
    if (config.debug_sleep_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(config.debug_sleep_s));
    if (recorder.StopRequested()) {
      p.wall_s = wall();
      SaveProgress(p, recorder);
      return;
    }
  }
  recorder.Metric("time.cell_s", p.episodes_done, wall());
}

}  // namespace

const harness::ParamTable<RandomConfig>& RandomParamTable() {
  using C = RandomConfig;
  static const auto table =
      harness::ParamTable<C>("random.")
          .Enum(PSL_FIELD(C, debug_fail), kDebugFailNames,
                "testing only: make the cell die this way on purpose (exit = _Exit(7); hang ignores SIGTERM)")
          .Int(PSL_FIELD(C, debug_fail_at), 0, std::nullopt,
               "testing only: training-episode count at which random.debug_fail strikes")
          .Float(PSL_FIELD(C, debug_sleep_s), 0.0, 60.0,
                 "testing only: sleep after each training episode, s (slows a cell so tests can interrupt it)");
  return table;
}

MethodInfo RandomMethod() {
  MethodInfo info;
  info.name = "random";
  info.doc = "uniform random actions in [-1, 1]; the floor every learner should beat";
  info.params = RandomParamTable().Specs();
  info.make = [] { return std::make_unique<RandomMethodImpl>(); };
  return info;
}

}  // namespace methods

#include "methods/rl/trainer.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "methods/evaluation.h"
#include "methods/rl/drqv2.h"
#include "methods/rl/frame_stack.h"
#include "methods/rl/replay.h"

namespace methods::rl {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Seeds of the agent (weights, noise) and of replay sampling, derived from the cell seed.
constexpr uint64_t kAgentSeedSalt = 0x6167656e74ull;   // "agent"
constexpr uint64_t kReplaySeedSalt = 0x7265706cull;    // "repl"

// The config with its derived planned_agent_steps: every training episode runs to its horizon (stage ends and
// time limits bootstrap; only a simulation fault ends one early), so the budget in agent steps is known up front.
DrQV2Config WithPlannedSteps(DrQV2Config cfg, const methods::Budget& budget, const AgentEnv& env) {
  cfg.planned_agent_steps = budget.train_episodes * env.episode_agent_steps();
  return cfg;
}

// Running means of update metrics between two evaluation points.
struct MetricMeans {
  std::map<std::string, double> sum;
  std::map<std::string, int64_t> count;  // per key: an update may omit a key (no actor step)
  int64_t n = 0;
  void Add(const Metrics& m) {
    for (const auto& [k, v] : m) {
      sum[k] += v;
      ++count[k];
    }
    ++n;
  }
  double Mean(const std::string& k) const { return sum.at(k) / static_cast<double>(count.at(k)); }
};

// Critic and policy diagnostics over the evaluation episodes of one point (methods/rl/README.md "Logged metrics"):
// the critic's value of the deterministic policy against what the policy then earned.
struct EvalDiagnostics {
  double q_first = 0;   // sum over episodes of min(Q1,Q2)(s_0, pi(s_0))
  double q_gap = 0;     // sum of Q(s_0) - (sum_t gamma^t r_t + gamma^T Q(s_T)): > 0 means the critic overestimates
  double q_all = 0;     // sum over every evaluated state of Q(s_t, pi(s_t))
  int64_t states = 0;   // states in q_all
  int64_t saturated = 0, components = 0;  // action components with |a| > 0.99, of all evaluated components
  std::vector<double> abs_action;         // per action dimension: sum of |a_i| over evaluated states
  std::vector<double> sum_action;         // per action dimension: sum of a_i (its sign: e.g. gripper closing)
  double last_reward = 0;  // sum over episodes of the last step's reward
  int episodes = 0;
};

class Trainer {
 public:
  Trainer(const CellContext& ctx, const DrQV2Config& cfg, const TrainerOptions& opt, const AgentEnvFactory& make,
          harness::Recorder& rec)
      : ctx_(ctx), cfg_(cfg), opt_(opt), rec_(rec), train_env_(make(ctx.make_env())), eval_env_(make(ctx.make_env())),
        spec_(train_env_->spec()),
        agent_(WithPlannedSteps(cfg, ctx.budget, *train_env_), spec_, train_env_->action_dim(), ctx.seed ^ kAgentSeedSalt),
        replay_(spec_, train_env_->action_dim(),
                ReplayBuffer::CapacityFor(spec_, train_env_->action_dim(), cfg.replay_capacity, cfg.replay_memory_gb)),
        replay_rng_(ctx.seed ^ kReplaySeedSalt), stack_(spec_) {
    if (opt.action_repeat < 1) throw std::invalid_argument("TrainerOptions.action_repeat must be >= 1");
    seed_steps_ = cfg.num_seed_frames / opt.action_repeat;
    if (!rec.CheckpointDir().empty()) ckpt_dir_ = fs::path(rec.CheckpointDir());
  }

  TrainSummary Run();

 private:
  void TrainEpisode();
  methods::EpisodeOutcome EvalEpisode(uint64_t seed);
  void EvaluateNow();
  void RecordEvalDiagnostics();
  double WallNow() const { return wall_before_ + std::chrono::duration<double>(Clock::now() - started_).count(); }
  void SaveCheckpoint();
  bool LoadCheckpoint();

  const CellContext& ctx_;
  DrQV2Config cfg_;
  TrainerOptions opt_;
  harness::Recorder& rec_;
  std::unique_ptr<AgentEnv> train_env_, eval_env_;
  ObsSpec spec_;
  DrQV2 agent_;
  ReplayBuffer replay_;
  Rng replay_rng_;
  FrameStack stack_;
  Batch batch_;
  fs::path ckpt_dir_;
  int64_t seed_steps_ = 0;
  // Progress (all of it in the checkpoint).
  int64_t episode_ = 0, agent_step_ = 0, env_steps_ = 0, updates_total_ = 0;
  double wall_before_ = 0;  // wall time of earlier attempts
  // This attempt only.
  Clock::time_point started_ = Clock::now();
  TrainSummary summary_;
  MetricMeans means_;          // update metrics
  MetricMeans episode_means_;  // AgentEnv::EpisodeMetrics of training episodes
  EvalDiagnostics eval_diag_;  // of the evaluation point being run
  double sample_s_ = 0, update_s_ = 0;
};

void Trainer::TrainEpisode() {
  Observation obs = train_env_->Reset(methods::TrainEpisodeSeed(ctx_.seed, episode_));
  replay_.AddFirst(obs);
  stack_.Reset(obs);
  harness::EpisodeRecord rec;
  rec.phase = "train";
  rec.index = episode_;
  for (bool done = false; !done;) {
    std::vector<float> action = agent_.Act(stack_.state(), stack_.pixels(), agent_step_, /*eval=*/false);
    if (opt_.explore) opt_.explore(&action, agent_step_);
    if (agent_step_ >= seed_steps_ && agent_step_ % cfg_.update_every_steps == 0 && replay_.transitions() > 0) {
      const auto t0 = Clock::now();
      replay_.Sample(cfg_.batch_size, cfg_.nstep, cfg_.discount, spec_.pixels() ? cfg_.augment_pad : 0, &replay_rng_,
                     &batch_);
      const auto t1 = Clock::now();
      Metrics m = agent_.Update(batch_, agent_step_);
      m["rl.replay_sample_age"] = batch_.mean_age;
      const auto t2 = Clock::now();
      sample_s_ += std::chrono::duration<double>(t1 - t0).count();
      update_s_ += std::chrono::duration<double>(t2 - t0).count();
      means_.Add(m);
      ++updates_total_;
      ++summary_.updates;
    }
    AgentStep step = train_env_->Step(action);
    replay_.Add(action, static_cast<float>(step.reward), step.terminated, step.truncated, step.obs, step.success);
    stack_.Push(step.obs);
    ++agent_step_;
    env_steps_ += step.env_steps;
    rec.ret += step.reward;
    rec.length += step.env_steps;
    rec.success = rec.success || step.success;
    done = step.terminated || step.truncated;
  }
  rec.stages_completed = train_env_->stages_completed();
  episode_means_.Add(train_env_->EpisodeMetrics());
  rec_.Episode(rec);
  rec_.Heartbeat();
  ++episode_;
}

methods::EpisodeOutcome Trainer::EvalEpisode(uint64_t seed) {
  FrameStack stack(spec_);
  stack.Reset(eval_env_->Reset(seed));
  methods::EpisodeOutcome out;
  EvalDiagnostics& d = eval_diag_;
  double q_first = 0, disc_return = 0, disc = 1, last_reward = 0;
  bool terminal = false;
  for (bool done = false; !done;) {
    std::vector<float> action = agent_.Act(stack.state(), stack.pixels(), agent_step_, /*eval=*/true);
    const double q = agent_.Value(stack.state(), stack.pixels(), action);
    if (out.length == 0) q_first = q;
    d.q_all += q;
    ++d.states;
    d.abs_action.resize(action.size());
    d.sum_action.resize(action.size());
    for (size_t i = 0; i < action.size(); ++i) {
      d.saturated += std::abs(action[i]) > 0.99f ? 1 : 0;
      d.abs_action[i] += std::abs(action[i]);
      d.sum_action[i] += action[i];
    }
    d.components += static_cast<int64_t>(action.size());
    AgentStep step = eval_env_->Step(action);
    stack.Push(step.obs);
    disc_return += disc * step.reward;
    disc *= cfg_.discount;
    last_reward = step.reward;
    terminal = step.terminated;
    out.ret += step.reward;
    out.length += step.env_steps;
    out.success = out.success || step.success;
    done = step.terminated || step.truncated;
  }
  // The value the critic should have given s_0: the discounted return earned, plus the bootstrapped tail.
  const double tail = terminal ? 0.0
                               : agent_.Value(stack.state(), stack.pixels(),
                                              agent_.Act(stack.state(), stack.pixels(), agent_step_, /*eval=*/true));
  d.q_first += q_first;
  d.q_gap += q_first - (disc_return + disc * tail);
  d.last_reward += last_reward;
  ++d.episodes;
  out.stages_completed = eval_env_->stages_completed();
  return out;
}

void Trainer::EvaluateNow() {
  envs::Env* eval_env = &eval_env_->env();
  auto run = [this, eval_env](envs::Env& env, uint64_t seed) {
    if (&env != eval_env) throw std::logic_error("rl trainer: evaluation was handed another env instance");
    return EvalEpisode(seed);
  };
  eval_diag_ = {};
  summary_.last_point = methods::Evaluate(ctx_, *eval_env, run, episode_, env_steps_, WallNow(), rec_);
  RecordEvalDiagnostics();
  // Update statistics since the previous point, keyed by agent step.
  for (const auto& [k, v] : means_.sum) rec_.Metric(k, agent_step_, means_.Mean(k));
  if (means_.n > 0) {
    rec_.Metric("time.update_s", agent_step_, update_s_ / static_cast<double>(means_.n));
    rec_.Metric("time.sample_s", agent_step_, sample_s_ / static_cast<double>(means_.n));
  }
  for (const auto& [k, v] : episode_means_.sum)
    rec_.Metric(k, agent_step_, episode_means_.Mean(k));
  episode_means_ = {};
  rec_.Metric("rl.updates", agent_step_, static_cast<double>(updates_total_));
  rec_.Metric("rl.replay_transitions", agent_step_, static_cast<double>(replay_.transitions()));
  rec_.Metric("rl.replay_success_share", agent_step_, replay_.SuccessShare());
  means_ = {};
  sample_s_ = update_s_ = 0;
}

void Trainer::RecordEvalDiagnostics() {
  const EvalDiagnostics& d = eval_diag_;
  if (d.episodes == 0) return;
  const double n = d.episodes;
  rec_.Metric("eval.q_first", agent_step_, d.q_first / n);
  rec_.Metric("eval.q_gap", agent_step_, d.q_gap / n);
  rec_.Metric("eval.q_mean", agent_step_, d.q_all / static_cast<double>(d.states));
  rec_.Metric("eval.action_saturation", agent_step_, static_cast<double>(d.saturated) / static_cast<double>(d.components));
  rec_.Metric("eval.last_reward", agent_step_, d.last_reward / n);
  for (size_t i = 0; i < d.abs_action.size(); ++i) {
    rec_.Metric(fmt::format("eval.action_abs.{}", i), agent_step_, d.abs_action[i] / static_cast<double>(d.states));
    rec_.Metric(fmt::format("eval.action_mean.{}", i), agent_step_, d.sum_action[i] / static_cast<double>(d.states));
  }
}

void Trainer::SaveCheckpoint() {
  if (ckpt_dir_.empty()) return;
  const fs::path fresh = ckpt_dir_ / "ckpt.new", live = ckpt_dir_ / "ckpt", old = ckpt_dir_ / "ckpt.old";
  fs::remove_all(fresh);
  fs::create_directories(fresh);
  agent_.Save((fresh / "agent.pt").string());
  replay_.Save((fresh / "replay.bin").string());
  std::ostringstream rng;
  rng << replay_rng_;
  nlohmann::json j = {{"episode", episode_},      {"agent_step", agent_step_}, {"env_steps", env_steps_},
                      {"updates", updates_total_}, {"wall_s", WallNow()},      {"replay_rng", rng.str()},
                      {"spec", spec_.ToString()}};
  {
    std::ofstream f(fresh / "trainer.json");
    f << j.dump(1);
    if (!f) throw std::runtime_error(fmt::format("cannot write checkpoint {}", (fresh / "trainer.json").string()));
  }
  fs::remove_all(old);
  if (fs::exists(live)) fs::rename(live, old);
  fs::rename(fresh, live);
  fs::remove_all(old);
}

bool Trainer::LoadCheckpoint() {
  if (ckpt_dir_.empty()) return false;
  fs::path dir = ckpt_dir_ / "ckpt";
  if (!fs::exists(dir / "trainer.json")) dir = ckpt_dir_ / "ckpt.old";  // killed between the two renames
  if (!fs::exists(dir / "trainer.json")) return false;
  std::ifstream f(dir / "trainer.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  if (j.at("spec").get<std::string>() != spec_.ToString())
    throw std::runtime_error(fmt::format("checkpoint {} is for observations {}, this cell uses {}", dir.string(),
                                         j.at("spec").get<std::string>(), spec_.ToString()));
  agent_.Load((dir / "agent.pt").string());
  replay_.Load((dir / "replay.bin").string());
  std::istringstream rng(j.at("replay_rng").get<std::string>());
  rng >> replay_rng_;
  episode_ = j.at("episode");
  agent_step_ = j.at("agent_step");
  env_steps_ = j.at("env_steps");
  updates_total_ = j.at("updates");
  wall_before_ = j.at("wall_s");
  return true;
}

TrainSummary Trainer::Run() {
  const bool resumed = LoadCheckpoint();
  summary_.start_episode = episode_;
  if (ctx_.replay_eval_episode) {  // `psl-harness video`: the evaluation episode alone, nothing saved
    EvaluateNow();
    summary_.episodes_done = episode_;
    return summary_;
  }
  // A fresh cell evaluates the untrained policy first; a resumed one recorded its last point already.
  if (!resumed && methods::IsEvalPoint(ctx_.budget, 0)) {
    EvaluateNow();
    SaveCheckpoint();
  }
  while (episode_ < ctx_.budget.train_episodes) {
    if (rec_.StopRequested()) {
      SaveCheckpoint();
      summary_.stopped = true;
      break;
    }
    TrainEpisode();
    if (methods::IsEvalPoint(ctx_.budget, episode_)) {
      EvaluateNow();
      SaveCheckpoint();
    }
  }
  summary_.episodes_done = episode_;
  summary_.agent_steps = agent_step_;
  summary_.env_steps = env_steps_;
  return summary_;
}

}  // namespace

TrainSummary Train(const CellContext& ctx, const DrQV2Config& cfg, const TrainerOptions& options,
                   const AgentEnvFactory& make_agent_env, harness::Recorder& recorder) {
  Trainer trainer(ctx, cfg, options, make_agent_env, recorder);
  return trainer.Run();
}

}  // namespace methods::rl

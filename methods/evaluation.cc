// The shared evaluation protocol (see evaluation.h). Seeds come from a SplitMix64 hash of (cell seed, stream,
// index); the top bit tells the streams apart, so a training seed never equals an evaluation seed.
#include "methods/evaluation.h"

#include <fmt/format.h>

#include <stdexcept>

namespace methods {
namespace {

// SplitMix64 finalizer (Steele et al. 2014): a bijective 64-bit mix with good avalanche.
uint64_t Mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

constexpr uint64_t kTopBit = 1ull << 63;
constexpr uint64_t kTrainStream = 0x747261696eull;  // "train"
constexpr uint64_t kEvalStream = 0x6576616cull;     // "eval"

uint64_t StreamSeed(uint64_t cell_seed, uint64_t stream, int64_t index) {
  return Mix(Mix(cell_seed ^ Mix(stream)) + static_cast<uint64_t>(index));
}

// Which evaluation point of the cell this is: points sit at training episode 0, eval_every, 2*eval_every, ...
// plus possibly a final one at train_episodes; ceil() numbers that final one right after the last multiple.
int64_t EvalPointNumber(const Budget& budget, int64_t at_episode) {
  if (budget.eval_every <= 0) return 0;
  return (at_episode + budget.eval_every - 1) / budget.eval_every;
}

}  // namespace

uint64_t TrainEpisodeSeed(uint64_t cell_seed, int64_t episode) {
  return StreamSeed(cell_seed, kTrainStream, episode) & ~kTopBit;
}

uint64_t EvalEpisodeSeed(uint64_t cell_seed, int64_t i) { return StreamSeed(cell_seed, kEvalStream, i) | kTopBit; }

bool IsEvalPoint(const Budget& budget, int64_t episodes_done) {
  if (episodes_done == 0 || episodes_done == budget.train_episodes) return true;
  return budget.eval_every > 0 && episodes_done % budget.eval_every == 0 && episodes_done < budget.train_episodes;
}

int64_t PlannedEpisodes(const Budget& budget, bool learns) {
  if (!learns || budget.train_episodes <= 0) return budget.eval_episodes;
  const int64_t t = budget.train_episodes;
  // Points at 0, eval_every, 2 eval_every, ... below t, and the final one at t.
  const int64_t points = (budget.eval_every > 0 ? (t - 1) / budget.eval_every + 1 : 1) + 1;
  return t + points * budget.eval_episodes;
}

harness::CurvePoint Evaluate(const CellContext& ctx, envs::Env& eval_env, const EpisodeRunner& run,
                             int64_t at_episode, int64_t env_steps, double wall_s, harness::Recorder& recorder) {
  int64_t n = ctx.budget.eval_episodes, first = 0;
  if (n <= 0)
    throw std::logic_error(fmt::format("budget '{}': eval_episodes must be positive (got {})", ctx.budget.name, n));
  if (ctx.replay_eval_episode) {
    first = *ctx.replay_eval_episode;
    if (first < 0 || first >= n)
      throw std::invalid_argument(fmt::format("evaluation episode {} does not exist: budget '{}' evaluates episodes "
                                              "0 to {}", first, ctx.budget.name, n - 1));
    n = 1;
  }
  // Episode indices are a pure function of the evaluation point, so a resumed cell that repeats an
  // evaluation overwrites the same rows instead of adding new ones.
  const int64_t first_index = EvalPointNumber(ctx.budget, at_episode) * ctx.budget.eval_episodes;
  harness::CurvePoint point;
  point.episodes = at_episode;
  point.env_steps = env_steps;
  point.wall_s = wall_s;
  point.n_eval = static_cast<int>(n);
  int successes = 0;
  double return_sum = 0, stages_sum = 0;
  for (int64_t i = first; i < first + n; ++i) {
    const EpisodeOutcome out = run(eval_env, EvalEpisodeSeed(ctx.seed, i));
    harness::EpisodeRecord rec;
    rec.phase = "eval";
    rec.index = first_index + i;
    rec.at_episode = at_episode;
    rec.success = out.success;
    rec.ret = out.ret;
    rec.length = out.length;
    rec.stages_completed = out.stages_completed;
    recorder.Episode(rec);
    recorder.Heartbeat();
    successes += out.success ? 1 : 0;
    return_sum += out.ret;
    stages_sum += out.stages_completed;
  }
  point.success_rate = static_cast<double>(successes) / static_cast<double>(n);
  point.return_mean = return_sum / static_cast<double>(n);
  point.stages_mean = stages_sum / static_cast<double>(n);
  recorder.Curve(point);
  return point;
}

}  // namespace methods

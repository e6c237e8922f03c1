// The evaluation protocol shared by every method (paper Sec. 4; official code train.py): every `eval_every`
// training episodes, run `eval_episodes` deterministic episodes on a separate env instance with held-out
// seeds, and store one curve point plus one episode record per episode. Success of an episode = success at
// any step. Owner: runtime (methods/evaluation.cc).
#pragma once

#include <cstdint>
#include <functional>

#include "envs/env.h"
#include "harness/api/recorder.h"
#include "methods/method.h"

namespace methods {

// What one episode produced; filled by the method's episode runner.
struct EpisodeOutcome {
  bool success = false;       // success at any step
  double ret = 0;             // undiscounted return
  int length = 0;             // env steps
  int stages_completed = 0;   // plan stages whose termination condition held (0 for methods without stages)
};

// Runs one whole episode of a (deterministic, for evaluation) policy on `env`, starting with env.Reset(seed).
using EpisodeRunner = std::function<EpisodeOutcome(envs::Env& env, uint64_t seed)>;

// Seed of training episode `episode` and of evaluation episode `i` of a cell. The two streams never collide,
// and evaluation seeds are the same at every evaluation point (so curve points are comparable).
uint64_t TrainEpisodeSeed(uint64_t cell_seed, int64_t episode);
uint64_t EvalEpisodeSeed(uint64_t cell_seed, int64_t i);

// True when a learner that has completed `episodes_done` training episodes should evaluate now: at 0, at every
// multiple of eval_every, and at train_episodes (the final point). Planners (train_episodes == 0) evaluate once.
bool IsEvalPoint(const Budget& budget, int64_t episodes_done);

// Episodes (training and evaluation) a whole cell records: what progress and ETA are measured in. A method that
// does not learn (MethodInfo::learns false) runs one evaluation.
int64_t PlannedEpisodes(const Budget& budget, bool learns);

// Runs ctx.budget.eval_episodes episodes with `run` on `eval_env`, records each episode (phase "eval") and
// the curve point, and returns the point. Eval episode indices are (evaluation point number) * eval_episodes + i,
// with point number ceil(at_episode / eval_every), so repeating an evaluation after a resume overwrites its rows.
// `at_episode`/`env_steps`/`wall_s` describe training progress so far.
harness::CurvePoint Evaluate(const CellContext& ctx, envs::Env& eval_env, const EpisodeRunner& run,
                             int64_t at_episode, int64_t env_steps, double wall_s, harness::Recorder& recorder);

}  // namespace methods

// The off-policy training loop shared by DrQ-v2 methods (DrQ-v2 train.py order; methods/rl/README.md, "DrQ-v2 as the
// official code writes it"): per agent step act -> update (past the seed phase, every update_every_steps) -> env step
// -> store; the shared evaluation protocol (methods/evaluation.h) at 0, every eval_every episodes and at the end; a
// checkpoint after every evaluation and when the harness asks to stop.
//
// Checkpoint (Recorder::CheckpointDir()/ckpt/): agent.pt (networks, three Adam states, agent RNG),
// replay.bin (the stored steps: the replay is saved, not rebuilt, so a resumed cell continues exactly),
// trainer.json (episode counter, agent steps, env steps, wall time, train-episode index, replay-sampling RNG).
// A new checkpoint is written to ckpt.new/ and swapped in by rename, so a kill never leaves a half one.
// On start, an existing checkpoint is loaded: the episode counter continues, and evaluation points already
// recorded are not repeated. With rl.threads=1 a resumed cell reproduces the uninterrupted one exactly.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "harness/api/recorder.h"
#include "methods/method.h"
#include "methods/rl/agent_env.h"
#include "methods/rl/config.h"

namespace methods::rl {

struct TrainerOptions {
  int action_repeat = 1;  // env steps per agent step (converts num_seed_frames to agent steps)
  // Optional: a method's own exploration (e.g. RAPS's random primitive), applied to each training action after the
  // agent chose it; the changed action is what the env gets and the replay stores. Evaluation actions are left be.
  // Its draws must come from agent_step (and the cell seed) alone, so that a resumed cell explores the same.
  std::function<void(std::vector<float>* action, int64_t agent_step)> explore = {};
};

// What a Train call did (for tests and logs).
struct TrainSummary {
  int64_t start_episode = 0;   // 0, or the episode a checkpoint resumed from
  int64_t episodes_done = 0;   // training episodes completed when Train returned
  int64_t agent_steps = 0;
  int64_t env_steps = 0;
  int64_t updates = 0;         // updates done in this call
  bool stopped = false;        // returned early because the harness asked to stop
  harness::CurvePoint last_point;  // the last evaluation point recorded in this call
};

// Trains a DrQ-v2 agent on ctx.task for ctx.budget.train_episodes episodes. make_agent_env wraps the env
// instances (one for training, one for evaluation). Throws on bad configuration or I/O failures.
TrainSummary Train(const CellContext& ctx, const DrQV2Config& cfg, const TrainerOptions& options,
                   const AgentEnvFactory& make_agent_env, harness::Recorder& recorder);

}  // namespace methods::rl

// The Recorder: how a running cell reports results. Methods call it; the harness implements it on top of
// the SQLite store. Methods never see the store itself.
#pragma once

#include <cstdint>
#include <string>

namespace harness {

// One evaluation point of a learning curve (or the single point of a planner's evaluation).
struct CurvePoint {
  int64_t episodes = 0;       // training episodes completed when this evaluation ran
  int64_t env_steps = 0;      // training env steps completed (after action repeat)
  double wall_s = 0;          // seconds of cell wall time so far, including earlier attempts
  double success_rate = 0;    // fraction of eval episodes with success at any step, [0, 1]
  double return_mean = 0;     // mean undiscounted eval return
  double stages_mean = 0;     // mean number of plan stages completed per eval episode
  int n_eval = 0;             // number of eval episodes behind this point
};

// One finished episode, training or evaluation.
struct EpisodeRecord {
  std::string phase;          // "train" or "eval"
  int64_t index = 0;          // running count within (cell, phase), from 0; unique per (cell, phase)
  int64_t at_episode = 0;     // eval only: the training-episode count of the evaluation point
  bool success = false;       // success at any step
  double ret = 0;             // undiscounted return
  int length = 0;             // env steps
  int stages_completed = 0;   // plan stages whose termination condition held
};

// Thread-compatible, not thread-safe: one Recorder per cell, used from the cell's thread.
class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void Curve(const CurvePoint& point) = 0;
  virtual void Episode(const EpisodeRecord& episode) = 0;
  // A named number at a step: timings ("time.update_s"), counters, failure reasons ("fail.ik").
  virtual void Metric(const std::string& key, int64_t step, double value) = 0;
  // Directory where a learner keeps its checkpoint; stable across attempts of the same cell.
  virtual std::string CheckpointDir() const = 0;
  // True once the harness asked the cell to stop (SIGTERM/SIGINT): reach a checkpoint and return.
  virtual bool StopRequested() const = 0;
  // Liveness ping; the harness uses it to tell running cells from ones whose process died.
  virtual void Heartbeat() {}
};

}  // namespace harness

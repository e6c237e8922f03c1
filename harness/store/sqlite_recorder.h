// The Recorder of a running cell, on top of the store. Every write is its own BEGIN IMMEDIATE transaction and an
// upsert keyed by the table's primary key, so a resumed cell that repeats an episode or an evaluation point
// overwrites its rows instead of duplicating them.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "harness/api/recorder.h"
#include "harness/store/store.h"

namespace harness {

class SqliteRecorder final : public Recorder {
 public:
  // `store` and `stop` must outlive the recorder; `stop` is set by the worker's SIGTERM/SIGINT handler.
  SqliteRecorder(Store* store, std::string cell_id, std::string checkpoint_dir, const std::atomic<bool>* stop);
  ~SqliteRecorder() override;

  void Curve(const CurvePoint& point) override;
  void Episode(const EpisodeRecord& episode) override;
  void Metric(const std::string& key, int64_t step, double value) override;
  std::string CheckpointDir() const override;
  bool StopRequested() const override { return stop_->load(); }
  // A no-op: the worker's heartbeat thread keeps cells.heartbeat fresh even while a method computes for
  // minutes without reporting, so methods may call this as often as they like at no cost.
  void Heartbeat() override {}

 private:
  Store* store_;
  std::string cell_id_;
  std::string checkpoint_dir_;
  const std::atomic<bool>* stop_;
  std::unique_ptr<Stmt> curve_, episode_, metric_;
};

}  // namespace harness

#include "harness/store/sqlite_recorder.h"

#include <filesystem>

namespace harness {

SqliteRecorder::SqliteRecorder(Store* store, std::string cell_id, std::string checkpoint_dir,
                               const std::atomic<bool>* stop)
    : store_(store), cell_id_(std::move(cell_id)), checkpoint_dir_(std::move(checkpoint_dir)), stop_(stop) {
  curve_ = std::make_unique<Stmt>(
      store_->db(),
      "INSERT OR REPLACE INTO curve(cell_id, episodes, env_steps, wall_s, success_rate, return_mean, stages_mean, "
      "n_eval) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  episode_ = std::make_unique<Stmt>(
      store_->db(),
      "INSERT OR REPLACE INTO episodes(cell_id, phase, ep_index, at_episode, success, ep_return, length, "
      "stages_completed) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  metric_ = std::make_unique<Stmt>(
      store_->db(), "INSERT OR REPLACE INTO metrics(cell_id, key, step, value) VALUES (?, ?, ?, ?)");
}

SqliteRecorder::~SqliteRecorder() = default;

void SqliteRecorder::Curve(const CurvePoint& p) {
  WriteTxn txn(*store_);
  curve_->Bind(1, cell_id_).Bind(2, p.episodes).Bind(3, p.env_steps).Bind(4, p.wall_s).Bind(5, p.success_rate);
  curve_->Bind(6, p.return_mean).Bind(7, p.stages_mean).Bind(8, p.n_eval).Run();
  txn.Commit();
}

void SqliteRecorder::Episode(const EpisodeRecord& e) {
  WriteTxn txn(*store_);
  episode_->Bind(1, cell_id_).Bind(2, e.phase).Bind(3, e.index).Bind(4, e.at_episode);
  episode_->Bind(5, e.success ? 1 : 0).Bind(6, e.ret).Bind(7, e.length).Bind(8, e.stages_completed).Run();
  txn.Commit();
}

void SqliteRecorder::Metric(const std::string& key, int64_t step, double value) {
  WriteTxn txn(*store_);
  metric_->Bind(1, cell_id_).Bind(2, key).Bind(3, step).Bind(4, value).Run();
  txn.Commit();
}

std::string SqliteRecorder::CheckpointDir() const {
  std::filesystem::create_directories(checkpoint_dir_);
  return checkpoint_dir_;
}

}  // namespace harness

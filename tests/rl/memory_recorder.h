// An in-memory harness::Recorder for the learner tests: keeps what a cell reported, gives it a scratch
// checkpoint folder, and can ask the cell to stop after a number of training episodes (as SIGTERM would).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/api/recorder.h"

namespace methods::rl::testing {

class MemoryRecorder final : public harness::Recorder {
 public:
  explicit MemoryRecorder(std::string checkpoint_dir, int stop_after_train_episodes = -1)
      : dir_(std::move(checkpoint_dir)), stop_after_(stop_after_train_episodes) {}
  void Curve(const harness::CurvePoint& p) override { curve.push_back(p); }
  void Episode(const harness::EpisodeRecord& e) override {
    episodes.push_back(e);
    if (e.phase == "train") ++train_episodes_;
  }
  void Metric(const std::string& key, int64_t step, double value) override { metrics[key][step] = value; }
  std::string CheckpointDir() const override { return dir_; }
  bool StopRequested() const override { return stop_after_ >= 0 && train_episodes_ >= stop_after_; }

  std::vector<harness::CurvePoint> curve;
  std::vector<harness::EpisodeRecord> episodes;
  std::map<std::string, std::map<int64_t, double>> metrics;

  std::vector<harness::EpisodeRecord> Phase(const std::string& phase) const {
    std::vector<harness::EpisodeRecord> out;
    for (const auto& e : episodes)
      if (e.phase == phase) out.push_back(e);
    return out;
  }

 private:
  std::string dir_;
  int stop_after_ = -1;
  int train_episodes_ = 0;
};

// A fresh, empty folder under the temp directory.
inline std::string ScratchDir(const std::string& name) {
  // Per process: other checkouts may run the same test at the same time, and a checkpoint left in a shared folder
  // would be resumed by the wrong run.
  const auto p = std::filesystem::temp_directory_path() / ("psl_rl_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace methods::rl::testing

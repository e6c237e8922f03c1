// Progress of a local run on stderr: on a terminal one live line (cells done/running/failed, episodes/s, ETA)
// redrawn in place, with finished cells printed above it; otherwise plain log lines, one per event plus a
// summary line every 30 s.
#pragma once

#include <chrono>
#include <string>

#include "harness/store.h"

namespace harness {

class ProgressReporter {
 public:
  ProgressReporter(Store* store, std::string experiment, int total);
  // A line that stays: a cell started, finished or failed.
  void Event(const std::string& line);
  // Current counts; redraws the live line at most every 0.5 s (terminal) or logs every 30 s.
  void Update(int done, int running, int failed);
  // Clears the live line.
  void Finish();

 private:
  std::string StatusLine(int done, int running, int failed);
  int64_t EpisodeCount();

  Store* store_;
  std::string experiment_;
  int total_;
  bool tty_;
  bool line_shown_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  int64_t episodes_at_start_ = 0;
};

}  // namespace harness

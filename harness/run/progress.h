// Progress of a local run on stderr: on a terminal one live line (cells done/running/failed, episodes/s, ETA)
// redrawn in place, with finished cells printed above it; otherwise plain log lines, one per event plus a
// summary line every 30 s.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "harness/store/store.h"

namespace harness {

// Remaining time of a run, as shown on the live line: from episodes (training and evaluation) recorded since the
// run began against the episodes its cells plan (methods::PlannedEpisodes), so that one long cell still gets an
// estimate; from finished cells while no episode has been recorded yet; "?" when neither is known.
std::string EtaText(double elapsed_s, int64_t episodes_done, int64_t episodes_planned, int cells_finished,
                    int cells_total);

class ProgressReporter {
 public:
  // `cell_ids`: the cells this run will run; `planned_episodes`: the episodes they record from scratch, all
  // together. Only their episodes count: another run that adds cells to the experiment, or runs some of its other
  // cells at the same time, does not move this run's count. A cell resumed from its checkpoint has recorded some
  // already; those count neither as done nor as to do, so the share and ETA cover what this run does.
  ProgressReporter(Store* store, std::vector<std::string> cell_ids, int64_t planned_episodes);
  // A line that stays: a cell started, finished or failed.
  void Event(const std::string& line);
  // Current counts; redraws the live line at most every 0.5 s (terminal) or logs every 30 s.
  void Update(int done, int running, int failed);
  // Clears the live line.
  void Finish();
  // Episodes the run's cells recorded since it began (the live line's count).
  int64_t EpisodesSinceStart();
  // Episodes the run's cells still had to record when it began (the live line's denominator).
  int64_t EpisodesToRecord() const { return episodes_to_record_; }

 private:
  std::string StatusLine(int done, int running, int failed);
  int64_t EpisodeCount();

  Store* store_;
  std::vector<std::string> cell_ids_;
  int total_;
  int64_t episodes_to_record_;
  bool tty_;
  bool line_shown_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  int64_t episodes_at_start_ = 0;
};

}  // namespace harness

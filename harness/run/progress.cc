#include "harness/run/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace harness {
namespace {

std::string Duration(double s) {
  if (s < 60) return fmt::format("{:.0f}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  return fmt::format("{}h{:02}m", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
}

}  // namespace

std::string EtaText(double elapsed_s, int64_t episodes_done, int64_t episodes_planned, int cells_finished,
                    int cells_total) {
  if (episodes_done > 0 && episodes_planned > 0) {
    const double left = static_cast<double>(std::max<int64_t>(0, episodes_planned - episodes_done));
    return Duration(elapsed_s / static_cast<double>(episodes_done) * left);
  }
  if (cells_finished > 0) return Duration(elapsed_s / cells_finished * (cells_total - cells_finished));
  return "?";
}

ProgressReporter::ProgressReporter(Store* store, std::vector<std::string> cell_ids, int64_t planned_episodes)
    : store_(store), cell_ids_(std::move(cell_ids)), total_(static_cast<int>(cell_ids_.size())),
      tty_(isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()), last_draw_(start_) {
  episodes_at_start_ = EpisodeCount();
  episodes_to_record_ = std::max<int64_t>(0, planned_episodes - episodes_at_start_);
}

// One indexed count per cell (the episodes key starts with cell_id), not one IN list: a grid may select thousands.
int64_t ProgressReporter::EpisodeCount() {
  Stmt q(store_->db(), "SELECT COUNT(*) FROM episodes WHERE cell_id = ?");
  int64_t n = 0;
  for (const std::string& id : cell_ids_) {
    q.Reset();
    q.Bind(1, id);
    if (q.Step()) n += q.Int(0);
  }
  return n;
}

int64_t ProgressReporter::EpisodesSinceStart() { return EpisodeCount() - episodes_at_start_; }

std::string ProgressReporter::StatusLine(int done, int running, int failed) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int64_t episodes = EpisodesSinceStart();
  const double eps = elapsed > 0 ? static_cast<double>(episodes) / elapsed : 0;
  const double share =
      episodes_to_record_ > 0 ? 100.0 * static_cast<double>(episodes) / static_cast<double>(episodes_to_record_) : 0;
  return fmt::format("cells {}/{} done, {} running, {} failed | episodes {}/{} ({:.0f}%), {:.1f}/s | elapsed {} | "
                     "ETA {}",
                     done, total_, running, failed, episodes, episodes_to_record_, std::min(share, 100.0), eps,
                     Duration(elapsed), EtaText(elapsed, episodes, episodes_to_record_, done + failed, total_));
}

void ProgressReporter::Event(const std::string& line) {
  if (tty_ && line_shown_) std::fputs("\r\033[K", stderr);
  line_shown_ = false;
  fmt::print(stderr, "{}\n", line);
}

void ProgressReporter::Update(int done, int running, int failed) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (tty_) {
    if (line_shown_ && since < 0.5) return;
    fmt::print(stderr, "\r\033[K{}", StatusLine(done, running, failed));
    line_shown_ = true;
  } else {
    if (since < 30) return;
    fmt::print(stderr, "progress: {}\n", StatusLine(done, running, failed));
  }
  last_draw_ = now;
}

void ProgressReporter::Finish() {
  if (tty_ && line_shown_) std::fputs("\r\033[K", stderr);
  line_shown_ = false;
}

}  // namespace harness

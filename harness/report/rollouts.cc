#include "harness/report/rollouts.h"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>

#include "harness/api/errors.h"
#include "harness/report/format.h"
#include "harness/report/video.h"
#include "harness/store/cells.h"
#include "harness/store/store.h"

namespace harness {
namespace {

std::string Summary(const EpisodeReplay& replay) {
  const EpisodeRecord& r = replay.outcome;
  std::string match = !replay.stored                  ? "the store has no record of this episode"
                      : ReplayMatchesStored(replay) ? "the same as the stored episode"
                                                    : "differs from the stored episode (newer checkpoint or build)";
  const std::string policy =
      r.at_episode > 0 ? fmt::format(" after {} training episodes", r.at_episode) : std::string(" (no training)");
  return fmt::format("seed {}, evaluation episode {}{}: {}, {} env steps, return {:.2f}; {}", replay.cell.seed,
                     replay.episode, policy, r.success ? "**success**" : "no success", r.length, r.ret, match);
}

Rollout Replay(const ResultTable& t, const std::string& label, const std::string& column, const std::string& id,
               const RolloutOptions& o) {
  Rollout out;
  out.row_label = label;
  out.column = ColumnTitle(t, column);
  out.cell_id = id;
  try {
    std::optional<CellRow> row;
    {
      Store store = Store::OpenReadOnly(o.db_path);
      row = LoadCell(store, id);
    }
    if (!row) throw UsageError(fmt::format("cell {} is not in {}", id, o.db_path));
    out.seed = row->seed;
    const EpisodeReplay replay = ReplayEvalEpisode(o.db_path, *row, o.episode, o.camera, o.width, o.height);
    const std::string stem = RolloutFileStem(label, out.column);
    out.strip = stem + "." + o.image;
    WriteEpisodeStrip(replay, o.strip_frames, (std::filesystem::path(o.out_dir) / out.strip).string());
    if (o.mp4) {
      WriteEpisodeVideo(replay, 0, (std::filesystem::path(o.out_dir) / (stem + ".mp4")).string());
      out.video = stem + ".mp4";
    }
    out.summary = Summary(replay);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

std::string Page(const ResultTable& t, const std::vector<Rollout>& rollouts, const RolloutOptions& o) {
  std::string md = fmt::format("# Rollouts: {}\n\n{}\n\n", t.grid_name, t.description);
  md += fmt::format(
      "One evaluation episode (index {} of the last evaluation point) per method and {}, replayed from the "
      "policy of the first finished cell (the lowest seed): {} frames from the reset state to the last one. "
      "Written by `psl-harness rollouts`.\n",
      o.episode, t.column_key == "task" ? "task" : t.column_key, o.strip_frames);
  std::string section;
  for (const Rollout& r : rollouts) {
    if (r.column != section) {
      section = r.column;
      md += fmt::format("\n## {}\n", section);
    }
    if (!r.error.empty()) {
      md += fmt::format("\n**{}** (cell {}): the replay failed: {}\n", r.row_label, r.cell_id.substr(0, 10), r.error);
      continue;
    }
    md += fmt::format("\n**{}** (cell {}): {}.{}\n\n![{} on {}]({})\n", r.row_label, r.cell_id.substr(0, 10),
                      r.summary, r.video.empty() ? "" : fmt::format(" [MP4]({})", r.video), r.row_label, r.column,
                      r.strip);
  }
  if (rollouts.empty()) md += "\nNo cell of this grid has finished yet.\n";
  return md;
}

}  // namespace

std::string RolloutFileStem(const std::string& row_label, const std::string& column) {
  std::string stem = row_label + "__" + column;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  return stem;
}

std::vector<Rollout> WriteRollouts(const ResultTable& t, const RolloutOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  std::vector<Rollout> rollouts;
  for (size_t c = 0; c < t.columns.size(); ++c)
    for (size_t r = 0; r < t.rows.size(); ++r) {
      // The lowest seed whose replay works (a cell's checkpoint may be gone); else the first one's error.
      std::optional<Rollout> chosen;
      for (const std::string& id : t.entries[r][c].finished_ids) {
        Rollout one = Replay(t, t.rows[r].label, t.columns[c], id, o);
        const bool ok = one.error.empty();
        if (!chosen || ok) chosen = std::move(one);
        if (ok) break;
      }
      if (chosen) rollouts.push_back(*chosen);
    }
  const std::string page = (std::filesystem::path(o.out_dir) / "rollouts.md").string();
  std::ofstream out(page);
  out << Page(t, rollouts, o);
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", page));
  return rollouts;
}

}  // namespace harness

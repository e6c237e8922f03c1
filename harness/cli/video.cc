// `psl-harness video CELL [--db DB] [--episode K] [--camera NAME] [--width W --height H] [--fps F] --out FILE.mp4`:
// runs evaluation episode K of a stored cell again from its checkpoint and writes it as an MP4 (harness/report/
// video.h). CELL is a cell id or a unique prefix of one (status prints 10 characters).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "harness/cli/cli.h"
#include "harness/report/video.h"
#include "harness/store/cells.h"
#include "harness/store/store.h"

namespace harness::cli {
namespace {

struct VideoOptions {
  std::string cell;
  std::string db = "results/psl.db";
  int64_t episode = 0;
  std::string camera;
  int width = 320;
  int height = 320;
  double fps = 0;
  std::string out;
  std::string strip;
  int strip_frames = 6;
};

CellRow ResolveCell(const std::string& db_path, const std::string& cell) {
  Store store = Store::OpenReadOnly(db_path);
  const std::vector<std::string> ids = CellIdsStartingWith(store, cell, 3);
  if (ids.empty()) throw UsageError(fmt::format("CELL {}: no cell of {} has an id starting so", cell, db_path));
  if (ids.size() > 1)
    throw UsageError(fmt::format("CELL {}: more than one cell starts so ({}, ...); give more characters", cell,
                                 fmt::join(ids, ", ")));
  return *LoadCell(store, ids.front());
}

void RunVideo(const VideoOptions& o) {
  const CellRow row = ResolveCell(o.db, o.cell);
  fmt::print("cell {} ({} {} seed {}, {}): replaying evaluation episode {} ...\n", row.id.substr(0, 10), row.method,
             row.task, row.seed, row.status, o.episode);
  const EpisodeReplay replay = ReplayEvalEpisode(o.db, row, o.episode, o.camera, o.width, o.height);
  const int frames = WriteEpisodeVideo(replay, o.fps, o.out);
  if (!o.strip.empty()) {
    WriteEpisodeStrip(replay, o.strip_frames, o.strip);
    fmt::print("wrote {}: {} frames side by side\n", o.strip, o.strip_frames);
  }
  const EpisodeRecord& r = replay.outcome;
  int steps = 0, tracked = 0, teleports = 0;
  for (const envs::RecordedFrame& f : replay.film.frames) {
    steps += f.event == envs::FrameEvent::kStep ? 1 : 0;
    tracked += f.event == envs::FrameEvent::kTrack ? 1 : 0;
    teleports += f.event == envs::FrameEvent::kTeleport ? 1 : 0;
  }
  fmt::print("wrote {}: {} frames of camera {}: the reset state, {} env steps of the policy (and Seq's settling "
             "steps), {} tracked Seq steps, {} Seq teleport waypoints\n", o.out, frames, replay.camera, steps, tracked, teleports);
  fmt::print("episode: policy after {} training episodes, {} env steps, return {:.3f}, {}\n", r.at_episode, r.length,
             r.ret, r.success ? "success" : "no success");
  if (!replay.stored)
    fmt::print("the store has no record of this evaluation episode (index {}) to compare with\n", r.index);
  else if (ReplayMatchesStored(replay))
    fmt::print("matches the cell's stored evaluation episode {} exactly\n", r.index);
  else
    fmt::print("differs from the cell's stored evaluation episode {} (stored: {}, return {:.3f}, {} steps): the "
               "checkpoint is newer than that evaluation or the build differs\n",
               r.index, replay.stored->success ? "success" : "no success", replay.stored->ret, replay.stored->length);
}

}  // namespace

void AddVideoCommand(CLI::App& app) {
  auto opts = std::make_shared<VideoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "video", "MP4 of one evaluation episode of a stored cell, re-run from its checkpoint, with text overlays");
  cmd->add_option("cell", opts->cell, "cell id, or a unique prefix of one (psl-harness status prints 10 characters)")
      ->required();
  cmd->add_option("--db", opts->db, "results database");
  cmd->add_option("--episode", opts->episode, "evaluation episode index within an evaluation point")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--camera", opts->camera,
                  "camera to film (default: frontview, else agentview, else the task's first camera)");
  cmd->add_option("--width", opts->width, "frame width, px")->check(CLI::Range(16, 2048));
  cmd->add_option("--height", opts->height, "frame height, px")->check(CLI::Range(16, 2048));
  cmd->add_option("--fps", opts->fps, "frames per second (default: real time, one frame per env step)");
  cmd->add_option("--out", opts->out, "output MP4")->required();
  cmd->add_option("--strip", opts->strip, "also write a PNG of --strip-frames frames side by side (for READMEs)");
  cmd->add_option("--strip-frames", opts->strip_frames, "frames in the --strip PNG, evenly spaced")
      ->check(CLI::Range(1, 32));
  cmd->callback([opts] { RunVideo(*opts); });
}

}  // namespace harness::cli

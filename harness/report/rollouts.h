// `psl-harness rollouts GRID`: a page of first frames per method and task for a grid (issue 18's "embed a GIF or
// first frames per method"). For every row and column of the grid's table it replays one evaluation episode of the
// first finished cell there whose replay works (the lowest seed; a cell's checkpoint may be gone) and writes a PNG
// strip of frames, optionally the MP4,
// and a Markdown page that embeds them, so a README can link one file per grid. Owner: results.
#pragma once

#include <string>
#include <vector>

#include "harness/report/table.h"

namespace harness {

struct RolloutOptions {
  std::string db_path;
  std::string out_dir;
  int64_t episode = 0;     // evaluation episode index within the cell's last evaluation point
  std::string camera;      // "" = the replay's default (frontview, else agentview, else the first camera)
  int width = 320;
  int height = 320;
  int strip_frames = 4;
  bool mp4 = false;        // also write each episode as an MP4 beside its strip
  std::string image = "png";  // the strips' format: png, or jpg (about half the size, for committed pages)
};

// One replayed (row, column) of the table.
struct Rollout {
  std::string row_label;   // the table's row name (the paper's, else method and swept setting)
  std::string column;      // the column's value (a task, or an ablation value)
  std::string cell_id;
  int64_t seed = 0;
  std::string strip;       // file name in out_dir ("" when the replay failed)
  std::string video;       // file name in out_dir, with RolloutOptions::mp4
  std::string summary;     // one line: the policy's training episodes, success, length, return, match
  std::string error;       // why the replay failed ("" = it did not)
};

// File-name-safe text: letters, digits, '.', '-' kept, everything else '_'.
std::string RolloutFileStem(const std::string& row_label, const std::string& column);

// Replays and writes the files for every entry of `table` with a finished cell, then `out_dir`/rollouts.md. A
// replay that throws is recorded in its Rollout (and on the page) and the others go on.
std::vector<Rollout> WriteRollouts(const ResultTable& table, const RolloutOptions& options);

}  // namespace harness

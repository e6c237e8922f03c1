// Rollout videos of stored cells (`psl-harness video`): one evaluation episode of a cell is run again, with the
// policy of the cell's latest checkpoint (a done learner's checkpoint is its final policy), in a fresh process
// and a fresh env whose camera films every step (envs/core/recording_env.h), and written as an MP4 with text
// overlays: the cell, the env step and reward, the stage (each Sequencing move starts one), and success.
// Evaluation is deterministic, so the replayed episode is the one the cell recorded at that evaluation point;
// the replay says so, or says how it differs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "envs/core/recording_env.h"
#include "harness/api/recorder.h"
#include "harness/store/cells.h"

namespace harness {

struct EpisodeReplay {
  CellRow cell;
  int64_t episode = 0;             // evaluation episode index within a point, 0 .. eval_episodes - 1
  std::string camera;              // the camera filmed
  envs::EpisodeFilm film;          // the frames, the reset state first
  EpisodeRecord outcome;           // what the replayed episode gave (index and at_episode as the cell stores them)
  std::optional<EpisodeRecord> stored;  // the cell's own record of the same episode, when the store has it
  int horizon = 0;                 // the task's horizon, env steps
  double step_s = 0;               // simulated seconds per env step (the real-time frame period)
};

// Runs evaluation episode `episode` of the cell `row` from `db_path`'s store, filming `camera` ("" = the task's
// frontview, else agentview, else its first camera) at width x height. Throws UsageError for an unknown camera or
// episode index, or a done learner without its checkpoint; nothing is written to the store or the checkpoint.
EpisodeReplay ReplayEvalEpisode(const std::string& db_path, const CellRow& row, int64_t episode,
                                const std::string& camera, int width, int height);

// Writes the replay as an MP4 (OpenCV, MPEG-4 part 2) at `fps` frames per second (<= 0: real time), one frame
// per recorded frame, overlays drawn. Returns the number of frames written; throws when the file cannot be
// written.
int WriteEpisodeVideo(const EpisodeReplay& replay, double fps, const std::string& path);

// Writes a PNG contact sheet of the annotated frames: `count` frames evenly spaced from the reset state to the last
// frame, side by side. Throws when the file cannot be written.
void WriteEpisodeStrip(const EpisodeReplay& replay, int count, const std::string& path);

// True when the replay's outcome equals the stored record (success, return to 1e-9, length, stages).
bool ReplayMatchesStored(const EpisodeReplay& replay);

}  // namespace harness

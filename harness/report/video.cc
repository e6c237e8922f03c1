#include "harness/report/video.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "harness/api/errors.h"
#include "harness/run/attempt.h"
#include "harness/store/store.h"
#include "methods/evaluation.h"

namespace harness {
namespace {

// Keeps what the replayed evaluation reports and nothing else: the store and the checkpoint stay as they are.
class ReplayRecorder final : public Recorder {
 public:
  explicit ReplayRecorder(std::string checkpoint_dir) : checkpoint_dir_(std::move(checkpoint_dir)) {}
  void Curve(const CurvePoint&) override {}
  void Episode(const EpisodeRecord& episode) override {
    if (episode.phase == "eval") last_eval = episode;
  }
  void Metric(const std::string&, int64_t, double) override {}
  std::string CheckpointDir() const override { return checkpoint_dir_; }
  bool StopRequested() const override { return false; }
  std::optional<EpisodeRecord> last_eval;

 private:
  std::string checkpoint_dir_;
};

std::optional<EpisodeRecord> StoredEvalEpisode(const std::string& db_path, const std::string& cell_id, int64_t index) {
  Store store = Store::OpenReadOnly(db_path);
  Stmt q(store.db(), "SELECT at_episode, success, ep_return, length, stages_completed FROM episodes "
                     "WHERE cell_id = ? AND phase = 'eval' AND ep_index = ?");
  q.Bind(1, cell_id).Bind(2, index);
  if (!q.Step()) return std::nullopt;
  EpisodeRecord r;
  r.phase = "eval";
  r.index = index;
  r.at_episode = q.Int(0);
  r.success = q.Int(1) != 0;
  r.ret = q.Double(2);
  r.length = static_cast<int>(q.Int(3));
  r.stages_completed = static_cast<int>(q.Int(4));
  return r;
}

std::string ChooseCamera(const envs::TaskInfo& task, const std::string& asked) {
  const auto& cams = task.cameras;
  if (asked.empty()) {
    if (cams.empty()) throw UsageError(fmt::format("task {} has no camera to film", task.name));
    for (const char* view : {"frontview", "agentview"})  // the whole scene, robot and objects
      if (std::find(cams.begin(), cams.end(), view) != cams.end()) return view;
    return cams.front();
  }
  if (std::find(cams.begin(), cams.end(), asked) == cams.end())
    throw UsageError(fmt::format("--camera {}: task {} has no such camera (it has: {})", asked, task.name,
                                 fmt::join(cams, ", ")));
  return asked;
}

}  // namespace

EpisodeReplay ReplayEvalEpisode(const std::string& db_path, const CellRow& row, int64_t episode,
                                const std::string& camera, int width, int height) {
  const methods::MethodInfo* method = nullptr;
  methods::CellContext ctx = ContextForCell(row, &method);
  if (episode < 0 || episode >= ctx.budget.eval_episodes)
    throw UsageError(fmt::format("--episode {}: cell {} evaluates episodes 0 to {} (budget {})", episode,
                                 row.id.substr(0, 10), ctx.budget.eval_episodes - 1, ctx.budget.name));
  // A done learner without its checkpoint would replay an untrained policy under the cell's name: cells loaded by
  // `import` carry none, and `run --force` removes them.
  const std::string checkpoint = CheckpointDirFor(db_path, row.id);
  std::error_code ec;
  if (method->learns && row.status == "done" &&
      (!std::filesystem::is_directory(checkpoint, ec) || std::filesystem::is_empty(checkpoint, ec)))
    throw UsageError(fmt::format("cell {} ({} {} seed {}) is done but has no checkpoint in {} to replay its final "
                                 "policy from (cells loaded by `import` carry none)",
                                 row.id.substr(0, 10), row.method, row.task, row.seed, checkpoint));
  EpisodeReplay replay;
  replay.cell = row;
  replay.episode = episode;
  {
    const std::unique_ptr<envs::Env> probe = ctx.make_env();
    replay.camera = ChooseCamera(probe->task(), camera);
    replay.horizon = probe->task().horizon;
    replay.step_s = probe->task().physics_substeps * probe->task().physics_timestep_s;
  }
  auto film = std::make_shared<envs::EpisodeFilm>();
  const envs::CameraRequest request{replay.camera, width, height, true, false, false};
  const uint64_t seed = methods::EvalEpisodeSeed(ctx.seed, episode);
  ctx.make_env = [inner = ctx.make_env, request, seed, film] {
    return std::make_unique<envs::RecordingEnv>(inner(), request, seed, film);
  };
  ctx.replay_eval_episode = episode;
  ReplayRecorder recorder(checkpoint);
  method->make()->Run(ctx, recorder);
  if (!recorder.last_eval || film->frames.empty())
    throw std::runtime_error(fmt::format("cell {}: method {} ran no evaluation episode {} to film",
                                         row.id.substr(0, 10), row.method, episode));
  replay.outcome = *recorder.last_eval;
  replay.film = std::move(*film);
  replay.stored = StoredEvalEpisode(db_path, row.id, replay.outcome.index);
  return replay;
}

bool ReplayMatchesStored(const EpisodeReplay& replay) {
  if (!replay.stored) return false;
  const EpisodeRecord& a = replay.outcome;
  const EpisodeRecord& b = *replay.stored;
  return a.success == b.success && std::abs(a.ret - b.ret) <= 1e-9 * std::max(1.0, std::abs(b.ret)) &&
         a.length == b.length && a.stages_completed == b.stages_completed;
}

namespace {

void Text(cv::Mat& image, const std::string& text, int line, const cv::Scalar& colour) {
  const double scale = 0.35 * std::max(1.0, image.cols / 320.0);  // legible at 320 px, grows with the frame
  const cv::Point at(4, static_cast<int>((line + 1) * 36 * scale));
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

const char* EventName(envs::FrameEvent e) {
  switch (e) {
    case envs::FrameEvent::kReset: return "reset";
    case envs::FrameEvent::kStep: return "policy";
    case envs::FrameEvent::kTrack: return "Seq: tracking the planned path";
    case envs::FrameEvent::kTeleport: return "Seq: teleporting along the path";
  }
  return "";
}

// The frame as BGR with the overlays: cell, step and reward, stage and what moved the arm, success.
cv::Mat Annotated(const EpisodeReplay& replay, const envs::RecordedFrame& f, int stage) {
  cv::Mat rgb(f.frame.height, f.frame.width, CV_8UC3, const_cast<uint8_t*>(f.frame.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const cv::Scalar white(255, 255, 255), yellow(0, 220, 255), green(60, 220, 60);
  Text(bgr, fmt::format("{} {} seed {}, eval episode {}", replay.cell.method, replay.cell.task, replay.cell.seed,
                        replay.episode), 0, white);
  Text(bgr, fmt::format("policy after {} training episodes", replay.outcome.at_episode), 1, white);
  Text(bgr, fmt::format("step {}/{}  reward {:.3f}", f.env_step, replay.horizon, f.reward), 2, white);
  int line = 3;
  if (stage > 0) Text(bgr, fmt::format("stage {}", stage), line++, yellow);
  if (f.event != envs::FrameEvent::kStep) Text(bgr, EventName(f.event), line++, yellow);
  if (f.success) Text(bgr, "SUCCESS", line, green);
  return bgr;
}

// Every frame with its overlays, in order.
std::vector<cv::Mat> AnnotatedFrames(const EpisodeReplay& replay) {
  if (replay.film.frames.empty()) throw std::invalid_argument("the replay has no frames");
  std::vector<cv::Mat> out;
  out.reserve(replay.film.frames.size());
  int stage = 0;
  bool moving = false;  // the previous frame was a Sequencing move
  for (const envs::RecordedFrame& f : replay.film.frames) {
    // A Sequencing move (a run of teleports along the path, or of tracked steps) starts the next stage.
    const bool seq = f.event == envs::FrameEvent::kTeleport || f.event == envs::FrameEvent::kTrack;
    if (seq && !moving) ++stage;
    moving = seq;
    out.push_back(Annotated(replay, f, stage));
  }
  return out;
}

}  // namespace

int WriteEpisodeVideo(const EpisodeReplay& replay, double fps, const std::string& path) {
  const std::vector<cv::Mat> frames = AnnotatedFrames(replay);
  if (fps <= 0) fps = replay.step_s > 0 ? 1.0 / replay.step_s : 20.0;
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, frames.front().size());
  if (!writer.isOpened())
    throw std::runtime_error(fmt::format("cannot write video '{}' (OpenCV found no MPEG-4 encoder for it)", path));
  for (const cv::Mat& f : frames) writer.write(f);
  writer.release();
  return static_cast<int>(frames.size());
}

void WriteEpisodeStrip(const EpisodeReplay& replay, int count, const std::string& path) {
  const std::vector<cv::Mat> frames = AnnotatedFrames(replay);
  const int n = std::clamp(count, 1, static_cast<int>(frames.size()));
  std::vector<cv::Mat> picked;
  for (int i = 0; i < n; ++i) {
    const size_t at = n == 1 ? 0 : static_cast<size_t>(i) * (frames.size() - 1) / static_cast<size_t>(n - 1);
    picked.push_back(frames[at]);
  }
  cv::Mat sheet;
  cv::hconcat(picked, sheet);
  if (!cv::imwrite(path, sheet)) throw std::runtime_error(fmt::format("cannot write image '{}'", path));
}

}  // namespace harness

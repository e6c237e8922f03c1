// An Env that films one episode: it forwards every call to the Env it wraps and, while the episode that began with
// Reset(seed) for the chosen seed runs, renders one camera after that Reset, after every env step (Step and
// StepJointTarget) and after every TeleportArm, so a rollout video shows the Sequencing Module's jumps as well as
// the policy's steps. Any other Reset ends the filming. Used by `psl-harness video` (harness/report/video.h).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"

namespace envs {

// What the Env was asked to do just before a frame was rendered.
enum class FrameEvent { kReset, kStep, kTrack, kTeleport };

struct RecordedFrame {
  Frame frame;               // RGB only, as the camera request asked
  FrameEvent event = FrameEvent::kReset;
  int env_step = 0;          // env steps taken in the episode when it was rendered
  double reward = 0;         // reward of the step just taken (0 after a reset or teleport)
  bool success = false;      // the task's success test held at this step or at any earlier one of the episode
};

// The frames of the filmed episode, in order; empty until Reset(seed) ran.
struct EpisodeFilm {
  uint64_t seed = 0;
  std::vector<RecordedFrame> frames;
};

class RecordingEnv final : public Env {
 public:
  // `film` receives the frames; it may outlive this Env (the env instance that films is the method's).
  RecordingEnv(std::unique_ptr<Env> inner, CameraRequest camera, uint64_t seed, std::shared_ptr<EpisodeFilm> film);

  const TaskInfo& task() const override { return inner_->task(); }
  Obs Reset(uint64_t seed) override;
  StepResult Step(const Eigen::VectorXd& action) override;
  Frame Render(const CameraRequest& request) override { return inner_->Render(request); }
  void SetObservationCameras(std::vector<CameraRequest> requests) override {
    inner_->SetObservationCameras(std::move(requests));
  }
  State GetState() const override { return inner_->GetState(); }
  bool Success() const override { return inner_->Success(); }
  double Reward() const override { return inner_->Reward(); }
  int steps() const override { return inner_->steps(); }
  const mjModel* model() const override { return inner_->model(); }
  const mjData* data() const override { return inner_->data(); }
  const RobotInfo& robot() const override { return inner_->robot(); }
  void TeleportArm(const Eigen::VectorXd& q, int held_object = -1) override;
  bool IsGrasped(int object_index) const override { return inner_->IsGrasped(object_index); }
  StepResult StepJointTarget(const Eigen::VectorXd& q_target, double gripper_action) override;
  int sim_warnings() const override { return inner_->sim_warnings(); }

 private:
  void Film(FrameEvent event, double reward, bool success);

  std::unique_ptr<Env> inner_;
  CameraRequest camera_;
  uint64_t seed_;
  std::shared_ptr<EpisodeFilm> film_;
  bool filming_ = false;
  bool succeeded_ = false;  // success at any step of the filmed episode so far
};

}  // namespace envs

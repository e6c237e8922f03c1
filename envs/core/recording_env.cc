#include "envs/core/recording_env.h"

#include <stdexcept>
#include <utility>

namespace envs {

RecordingEnv::RecordingEnv(std::unique_ptr<Env> inner, CameraRequest camera, uint64_t seed,
                           std::shared_ptr<EpisodeFilm> film)
    : inner_(std::move(inner)), camera_(std::move(camera)), seed_(seed), film_(std::move(film)) {
  if (!inner_ || !film_) throw std::invalid_argument("RecordingEnv needs an env and a film to record into");
  camera_.rgb = true;
  camera_.depth = camera_.seg = false;
}

Obs RecordingEnv::Reset(uint64_t seed) {
  Obs obs = inner_->Reset(seed);
  filming_ = seed == seed_;
  if (filming_) {
    film_->seed = seed;
    film_->frames.clear();
    succeeded_ = false;
    Film(FrameEvent::kReset, 0.0, inner_->Success());
  }
  return obs;
}

StepResult RecordingEnv::Step(const Eigen::VectorXd& action) {
  StepResult r = inner_->Step(action);
  if (filming_) Film(FrameEvent::kStep, r.reward, r.success);
  return r;
}

StepResult RecordingEnv::StepJointTarget(const Eigen::VectorXd& q_target, double gripper_action) {
  StepResult r = inner_->StepJointTarget(q_target, gripper_action);
  if (filming_) Film(FrameEvent::kTrack, r.reward, r.success);
  return r;
}

void RecordingEnv::TeleportArm(const Eigen::VectorXd& q, int held_object) {
  inner_->TeleportArm(q, held_object);
  if (filming_) Film(FrameEvent::kTeleport, 0.0, inner_->Success());
}

void RecordingEnv::Film(FrameEvent event, double reward, bool success) {
  succeeded_ = succeeded_ || success;
  RecordedFrame f;
  f.frame = inner_->Render(camera_);
  f.event = event;
  f.env_step = inner_->steps();
  f.reward = reward;
  f.success = succeeded_;
  film_->frames.push_back(std::move(f));
}

}  // namespace envs

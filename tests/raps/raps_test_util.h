// Helpers of the RAPS tests: an Env decorator that records every low-level StepResult of a real env, the index of a
// primitive by name, and a scripted primitive sequence for the pick tasks (privileged object and region poses).
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "envs/env.h"
#include "envs/registry.h"
#include "methods/raps/library.h"

namespace methods::raps::testing {

// Forwards everything to a real env and keeps the StepResults of every Step since the last Reset.
class RecordingEnv final : public envs::Env {
 public:
  explicit RecordingEnv(std::unique_ptr<envs::Env> inner) : inner_(std::move(inner)) {}
  const envs::TaskInfo& task() const override { return inner_->task(); }
  envs::Obs Reset(uint64_t seed) override {
    steps_.clear();
    return inner_->Reset(seed);
  }
  envs::StepResult Step(const Eigen::VectorXd& action) override {
    steps_.push_back(inner_->Step(action));
    return steps_.back();
  }
  envs::Frame Render(const envs::CameraRequest& r) override { return inner_->Render(r); }
  void SetObservationCameras(std::vector<envs::CameraRequest> r) override { inner_->SetObservationCameras(std::move(r)); }
  envs::State GetState() const override { return inner_->GetState(); }
  bool Success() const override { return inner_->Success(); }
  double Reward() const override { return inner_->Reward(); }
  int steps() const override { return inner_->steps(); }
  const mjModel* model() const override { return inner_->model(); }
  const mjData* data() const override { return inner_->data(); }
  const envs::RobotInfo& robot() const override { return inner_->robot(); }
  void TeleportArm(const Eigen::VectorXd& q, int held) override { inner_->TeleportArm(q, held); }
  bool IsGrasped(int object_index) const override { return inner_->IsGrasped(object_index); }

  std::vector<envs::StepResult> steps_;

 private:
  std::unique_ptr<envs::Env> inner_;
};

inline int Index(const std::string& name, const Library& lib = RobosuiteLibrary()) {
  const int i = lib.Find(name);
  EXPECT_GE(i, 0) << name;
  return i;
}

// One primitive call: library index and the unscaled args vector (D values, action scale 1 = metres).
struct Call {
  int primitive;
  Eigen::VectorXd args;
};
inline Call MakeCall(const std::string& name, std::vector<double> values, const Library& lib = RobosuiteLibrary()) {
  const PrimitiveSpec& p = lib.primitives[Index(name, lib)];
  Call c{Index(name, lib), Eigen::VectorXd::Zero(lib.arg_dim)};
  for (size_t i = 0; i < values.size(); ++i) c.args[p.arg_offset + static_cast<int>(i)] = values[i];
  return c;
}

// The flat agent action [K scores | D args] that picks `c` (scores: +1 for it, -1 else).
inline std::vector<float> ActionFor(const Call& c, const Library& lib = RobosuiteLibrary()) {
  std::vector<float> a(lib.action_dim(), -1.0f);
  a[c.primitive] = 1.0f;
  for (int j = 0; j < lib.arg_dim; ++j) a[lib.num_primitives() + j] = static_cast<float>(c.args[j]);
  return a;
}

}  // namespace methods::raps::testing

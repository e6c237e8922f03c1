#include "methods/e2e/e2e_env.h"

#include <fmt/format.h>

#include <stdexcept>

#include "methods/rl/env_obs.h"

namespace methods::e2e {

E2EAgentEnv::E2EAgentEnv(std::unique_ptr<envs::Env> env, const E2EEnvOptions& options)
    : env_(std::move(env)), options_(options) {
  const envs::TaskInfo& task = env_->task();
  horizon_ = options.horizon > 0 ? options.horizon : task.horizon;
  if (horizon_ <= 0) throw std::invalid_argument(fmt::format("e2e: task {} has no horizon; set e2e.horizon", task.name));
  switch (options.obs) {
    case E2EObs::kStateGlobal:
      env_->SetObservationCameras({});
      spec_.state_dim = rl::GlobalStateDim(task, env_->GetState());
      break;
    case E2EObs::kStateGlobalLocal:
      env_->SetObservationCameras({});
      spec_.state_dim = rl::GlobalLocalStateDim(task, env_->GetState());
      break;
    case E2EObs::kFixed:
    case E2EObs::kFixedWrist:
      cameras_ = rl::CamerasForObs(std::string(harness::NameOf(kE2EObsNames, options.obs)), task);
      rl::RequestCameras(env_.get(), cameras_, options.image_size);
      spec_ = rl::PixelSpec(static_cast<int>(cameras_.size()), options.image_size, options.frame_stack);
      break;
  }
}

rl::Observation E2EAgentEnv::Observe(const envs::Obs& obs) const {
  if (spec_.pixels()) return {{}, rl::CameraFrame(obs, cameras_, spec_)};
  if (options_.obs == E2EObs::kStateGlobalLocal) return {rl::GlobalLocalState(env_->GetState(), obs), {}};
  return {rl::GlobalState(env_->GetState(), obs), {}};
}

rl::Observation E2EAgentEnv::Reset(uint64_t seed) { return Observe(env_->Reset(seed)); }

rl::AgentStep E2EAgentEnv::Step(const std::vector<float>& action) {
  const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXf>(action.data(), action.size()).cast<double>();
  rl::AgentStep out;
  envs::StepResult r;
  for (int k = 0; k < options_.action_repeat; ++k) {
    r = env_->Step(a);
    ++out.env_steps;
    out.reward += r.reward;
    out.success = out.success || r.success;
    out.terminated = r.terminated;  // e.g. unstable simulation: a true end, no bootstrap
    out.truncated = !r.terminated && env_->steps() >= horizon_;  // our horizon, not the task's PSL path length
    if (out.terminated || out.truncated) break;
  }
  out.obs = Observe(r.obs);
  return out;
}

}  // namespace methods::e2e

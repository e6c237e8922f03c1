#include "methods/raps/raps_env.h"

#include <fmt/format.h>

#include <stdexcept>

#include "methods/raps/action.h"
#include "methods/rl/env_obs.h"

namespace methods::raps {
namespace {

constexpr int kSingleStageHorizon = 5;  // RAPS's path length for single tasks
constexpr int kMultiStageHorizon = 15;  // and for multi-task (kitchen) sequences

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

int HorizonFor(const envs::TaskInfo& task, int horizon) {
  if (horizon > 0) return horizon;
  return task.plan.size() <= 1 ? kSingleStageHorizon : kMultiStageHorizon;
}

Selection SelectPrimitives(const std::string& task, const std::string& suite, const std::string& primitives) {
  Selection s;
  s.library = LibraryForSuite(suite);
  if (!s.library) {
    s.key = "task";
    s.error = fmt::format("{} is a {} task and raps has no {} primitive library; libraries: {}", task, suite, suite,
                          Joined(LibrarySuites()));
    return s;
  }
  PrimitiveSelection sel = ParsePrimitiveSelection(primitives, *s.library);
  s.enabled = std::move(sel.enabled);
  if (!sel.error.empty()) {
    s.key = "raps.primitives";
    s.error = sel.error;
  }
  return s;
}

Selection CheckedSelection(const envs::TaskInfo& task, const std::string& primitives) {
  Selection s = SelectPrimitives(task.name, task.suite, primitives);
  if (!s.ok()) throw std::invalid_argument(s.key + ": " + s.error);
  return s;
}

RapsAgentEnv::RapsAgentEnv(std::unique_ptr<envs::Env> env, const RapsEnvOptions& options)
    : env_(std::move(env)), options_(options), selection_(CheckedSelection(env_->task(), options.config.primitives)),
      executor_(*env_, *selection_.library, GotoExit{options.config.early_exit}) {
  const envs::TaskInfo& task = env_->task();
  horizon_ = HorizonFor(task, options.config.horizon);
  env_->SetObservationCameras({});  // the camera, if any, is rendered once per primitive (Observe)
  switch (options.config.obs) {
    case RapsObs::kStateGlobal:
      spec_.state_dim = rl::GlobalStateDim(task, env_->GetState());
      break;
    case RapsObs::kStateGlobalLocal:
      spec_.state_dim = rl::GlobalLocalStateDim(task, env_->GetState());
      break;
    case RapsObs::kFixed:
    case RapsObs::kFixedWrist:
      cameras_ = rl::CamerasForObs(std::string(harness::NameOf(kRapsObsNames, options.config.obs)), task);
      spec_ = rl::PixelSpec(static_cast<int>(cameras_.size()), options.image_size, options.frame_stack);
      break;
  }
  counts_.assign(selection_.library->num_primitives(), 0);
}

rl::Observation RapsAgentEnv::Observe(const envs::Obs& obs) {
  if (options_.config.obs == RapsObs::kStateGlobalLocal) return {rl::GlobalLocalState(env_->GetState(), obs), {}};
  if (!spec_.pixels()) return {rl::GlobalState(env_->GetState(), obs), {}};
  envs::Obs with_frames = obs;
  for (const std::string& cam : cameras_)
    with_frames.frames[cam] = env_->Render({cam, options_.image_size, options_.image_size, true, false, false});
  return {{}, rl::CameraFrame(with_frames, cameras_, spec_)};
}

rl::Observation RapsAgentEnv::Reset(uint64_t seed) {
  const envs::Obs obs = env_->Reset(seed);
  executor_.Reset(obs);
  primitives_done_ = 0;
  env_steps_ = 0;
  counts_.assign(counts_.size(), 0);
  return Observe(obs);
}

rl::AgentStep RapsAgentEnv::Step(const std::vector<float>& action) {
  const Decoded d = DecodeAction(action, *selection_.library, selection_.enabled, options_.config.action_scale);
  const PrimitiveResult r = executor_.Run(d.primitive, d.args);
  ++primitives_done_;
  ++counts_[d.primitive];
  env_steps_ += r.env_steps;
  rl::AgentStep out;
  out.reward = options_.config.reward == RapsReward::kSum ? r.reward : (r.success ? 1.0 : 0.0);
  out.success = r.success;
  out.terminated = r.terminated;  // a simulation fault: a true end, no bootstrap
  out.truncated = !r.terminated && primitives_done_ >= horizon_;
  out.env_steps = r.env_steps;
  out.obs = Observe(r.obs);
  return out;
}

std::map<std::string, double> RapsAgentEnv::EpisodeMetrics() const {
  std::map<std::string, double> m;
  if (primitives_done_ == 0) return m;
  for (int i = 0; i < selection_.library->num_primitives(); ++i)
    m["raps.share." + selection_.library->primitives[i].name] = static_cast<double>(counts_[i]) / primitives_done_;
  m["raps.env_steps"] = env_steps_;
  return m;
}

}  // namespace methods::raps

#include "methods/psl/learn_env.h"

#include <stdexcept>

#include "methods/rl/env_obs.h"

namespace methods::psl {

std::vector<float> LocalState(const seq::TargetPose& target, const envs::Obs& obs) {
  const Eigen::Quaterniond q_ee = obs.ee_quat_w.normalized();
  const Eigen::Vector3d p_rel = q_ee.conjugate() * (target.pos_w - obs.ee_pos_w);
  const Eigen::Quaterniond q_rel = q_ee.conjugate() * target.quat_w.normalized();
  std::vector<float> out;
  out.reserve(kStateLocalDim);
  rl::AppendPose(p_rel, q_rel, &out);
  rl::AppendProprio(obs, &out);
  return out;
}

std::vector<float> LocalObjectState(const seq::TargetPose& target, const std::optional<Eigen::Vector3d>& object_pos_w,
                                    const envs::Obs& obs) {
  const Eigen::Quaterniond q_ee = obs.ee_quat_w.normalized();
  std::vector<float> out = LocalState(target, obs);
  const Eigen::Vector3d object_rel =
      object_pos_w ? Eigen::Vector3d(q_ee.conjugate() * (*object_pos_w - obs.ee_pos_w)) : Eigen::Vector3d::Zero();
  out.insert(out.begin() + 7, {static_cast<float>(object_rel.x()), static_cast<float>(object_rel.y()),
                               static_cast<float>(object_rel.z())});
  return out;
}

PslAgentEnv::PslAgentEnv(std::unique_ptr<envs::Env> env, std::vector<seq::SeqStep> plan,
                         const seq::SeqConfig& seq_config, const PslEnvOptions& options)
    : env_(std::move(env)), options_(options) {
  const PslConfig& psl = options.psl;
  if (psl.action_repeat < 1) throw std::invalid_argument("psl.action_repeat must be >= 1");
  const envs::TaskInfo& task = env_->task();
  if (psl.obs == PslObs::kStateLocal) {
    spec_.state_dim = kStateLocalDim;
  } else if (psl.obs == PslObs::kStateLocalObject) {
    spec_.state_dim = kStateLocalObjectDim;
  } else if (psl.obs == PslObs::kStateGlobal) {
    spec_.state_dim = rl::GlobalStateDim(task, env_->GetState());
  } else {
    cameras_ = rl::CamerasForObs(std::string(harness::NameOf(kPslObsNames, psl.obs)), task);
    spec_ = rl::PixelSpec(static_cast<int>(cameras_.size()), options.image_size, options.frame_stack);
  }
  rl::RequestCameras(env_.get(), cameras_, options.image_size);
  seq_ = std::make_unique<seq::Sequencer>(env_.get(), std::move(plan), seq_config, psl.stage_termination);
}

rl::Observation PslAgentEnv::Observe(const envs::Obs& obs) const {
  if (spec_.pixels()) return {{}, rl::CameraFrame(obs, cameras_, spec_)};
  if (options_.psl.obs == PslObs::kStateLocal) return {LocalState(seq_->target(), obs), {}};
  if (options_.psl.obs == PslObs::kStateLocalObject) {
    const int object = seq_->stage_object();
    std::optional<Eigen::Vector3d> pos;
    if (object >= 0) pos = env_->GetState().objects.at(object).pos_w;
    return {LocalObjectState(seq_->target(), pos, obs), {}};
  }
  return {rl::GlobalState(env_->GetState(), obs), {}};
}

rl::Observation PslAgentEnv::Reset(uint64_t seed) {
  const envs::Obs obs = seq_->Reset(seed);
  reset_steps_ = env_->steps();  // Seq's move to the first stage (a tracked path, a settling step) counts too
  return Observe(obs);
}

rl::AgentStep PslAgentEnv::Step(const std::vector<float>& action) {
  const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXf>(action.data(), action.size()).cast<double>();
  rl::AgentStep out;
  envs::StepResult r;
  const int before = env_->steps();
  for (int k = 0; k < options_.psl.action_repeat; ++k) {
    r = seq_->Step(a);
    out.reward += r.reward;
    out.success = out.success || r.success;
    out.terminated = r.terminated;  // a simulation fault: a true end
    out.truncated = !r.terminated && r.truncated;  // the task horizon: bootstraps
    if (out.terminated || out.truncated) break;
  }
  out.env_steps = env_->steps() - before + reset_steps_;  // includes motion steps in track mode
  reset_steps_ = 0;
  out.obs = Observe(r.obs);
  return out;
}

}  // namespace methods::psl

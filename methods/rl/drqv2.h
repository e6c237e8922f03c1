// DrQ-v2 (Yarats et al., ICLR 2022; methods/rl/README.md, "DrQ-v2 as the official code writes it"): conv encoder
// (pixels) or identity (state), actor and twin critics with Linear->LayerNorm->tanh trunks, clipped double Q with
// n-step targets, a Polyak target critic, encoder trained by the critic loss only, DDPG-style actor loss, scheduled
// exploration std.
// Torch-free header (pimpl): <torch/torch.h> stays in drqv2.cc.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "methods/rl/config.h"
#include "methods/rl/obs_spec.h"
#include "methods/rl/replay.h"

namespace methods::rl {

// Losses and timings of one update, for the Recorder ("rl.critic_loss", "time.update_nn_s", ...).
using Metrics = std::map<std::string, double>;

class DrQV2 {
 public:
  // Builds networks and optimizers with weights drawn from `seed`; sets the torch thread count and device
  // from cfg. Throws std::invalid_argument for a bad spec or schedule, std::runtime_error for cuda without CUDA.
  DrQV2(const DrQV2Config& cfg, const ObsSpec& spec, int action_dim, uint64_t seed);
  ~DrQV2();
  DrQV2(const DrQV2&) = delete;
  DrQV2& operator=(const DrQV2&) = delete;

  // One action in [-1, 1]^action_dim for a network input (state: state_dim floats; pixels: H x W x stacked
  // channels, uint8). eval: the actor mean. Otherwise uniform random for the first num_expl_steps agent steps,
  // then mean + std(step) * N(0, 1) clamped to [-1, 1].
  std::vector<float> Act(const float* state, const uint8_t* pixels, int64_t step, bool eval);
  // One critic + encoder step, one actor step and the target update, on a sampled batch. Besides the losses,
  // the metrics carry what the learning-stability study needs (methods/rl/README.md "Logged metrics"): TD error,
  // gradient norms before the Adam steps, and the share of saturated actor outputs.
  Metrics Update(const Batch& batch, int64_t step);
  // min(Q1, Q2) of the online critic for one observation (as Act takes it) and action; no gradients, no RNG.
  double Value(const float* state, const uint8_t* pixels, const std::vector<float>& action);

  // Networks, optimizers and the agent's RNG; Load needs an agent built with the same cfg, spec and action size.
  void Save(const std::string& path) const;
  void Load(const std::string& path);

  double StddevAt(int64_t step) const;
  // True when the linked libtorch sees a CUDA device (what rl.device=auto picks).
  static bool CudaAvailable();
  // The GEMM behind the update's MLPs on the CPU: "onednn" or "torch" (methods/rl/README.md, "The update").
  static std::string GemmBackend();
  int64_t parameter_count() const;
  const std::string& device_name() const;
  const DrQV2Config& config() const { return cfg_; }

 private:
  struct Impl;
  DrQV2Config cfg_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace methods::rl

#include "methods/rl/drqv2.h"

#include <fmt/format.h>
#include <torch/cuda.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "methods/rl/schedule.h"

namespace methods::rl {
namespace {

using torch::Tensor;
namespace nn = torch::nn;

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// N(0, 1) noise drawn from the agent's own generator, so runs are reproducible and checkpointable.
Tensor Normal(std::vector<int64_t> shape, Rng* rng) {
  int64_t n = 1;
  for (int64_t s : shape) n *= s;
  std::normal_distribution<float> dist(0.0f, 1.0f);
  Tensor t = torch::empty(shape, torch::kFloat);
  float* p = t.data_ptr<float>();
  for (int64_t i = 0; i < n; ++i) p[i] = dist(*rng);
  return t;
}

// Orthogonal initialisation (as torch.nn.init.orthogonal_, with our generator): QR of a Gaussian matrix,
// signs fixed by diag(R), scaled by `gain`.
void Orthogonal(Tensor w, double gain, Rng* rng) {
  const int64_t rows = w.size(0), cols = w.numel() / rows;
  Tensor flat = Normal({rows, cols}, rng);
  if (rows < cols) flat = flat.t();
  auto [q, r] = torch::linalg_qr(flat);
  q = q * torch::sign(torch::diagonal(r));
  if (rows < cols) q = q.t();
  torch::NoGradGuard no_grad;
  w.copy_(q.reshape(w.sizes()) * gain);
}

// Linear: orthogonal gain 1; conv: orthogonal gain sqrt(2) (ReLU); biases 0 (DrQ-v2 utils.weight_init).
void InitWeights(nn::Module& module, Rng* rng) {
  for (auto& m : module.modules(/*include_self=*/false)) {
    if (auto* lin = m->as<nn::Linear>()) {
      Orthogonal(lin->weight, 1.0, rng);
      torch::NoGradGuard g;
      lin->bias.zero_();
    } else if (auto* conv = m->as<nn::Conv2d>()) {
      Orthogonal(conv->weight, std::sqrt(2.0), rng);
      torch::NoGradGuard g;
      conv->bias.zero_();
    }
  }
}

// 4 conv layers, 32 channels, 3x3, strides 2,1,1,1, ReLU; uint8 NHWC in, flattened features out.
struct EncoderImpl : nn::Module {
  nn::Sequential convs;
  int64_t repr_dim = 0;
  EncoderImpl(int in_channels, int height, int width) {
    convs = register_module(
        "convs", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in_channels, 32, 3).stride(2)), nn::ReLU(),
                                nn::Conv2d(nn::Conv2dOptions(32, 32, 3)), nn::ReLU(),
                                nn::Conv2d(nn::Conv2dOptions(32, 32, 3)), nn::ReLU(),
                                nn::Conv2d(nn::Conv2dOptions(32, 32, 3)), nn::ReLU()));
    const int64_t oh = (height - 3) / 2 + 1 - 6, ow = (width - 3) / 2 + 1 - 6;
    if (oh <= 0 || ow <= 0) throw std::invalid_argument(fmt::format("image {}x{} is too small for the encoder", height, width));
    repr_dim = 32 * oh * ow;
  }
  // NHWC uint8 viewed as NCHW with channels-last strides: 2x faster convolutions here (dependencies.md §4).
  Tensor forward(const Tensor& nhwc_uint8) {
    Tensor x = nhwc_uint8.permute({0, 3, 1, 2}).to(torch::kFloat).div_(255.0).sub_(0.5);
    return convs->forward(x).reshape({x.size(0), -1});
  }
};
TORCH_MODULE(Encoder);

nn::Sequential Trunk(int64_t in, int feature_dim) {
  return nn::Sequential(nn::Linear(in, feature_dim), nn::LayerNorm(nn::LayerNormOptions({feature_dim})), nn::Tanh());
}
nn::Sequential Mlp(int64_t in, int hidden, int64_t out) {
  return nn::Sequential(nn::Linear(in, hidden), nn::ReLU(), nn::Linear(hidden, hidden), nn::ReLU(),
                        nn::Linear(hidden, out));
}
// The critic head with LayerNorm after each hidden Linear (rl.critic_layernorm): bounds the features the last
// layer sees, a known stabilizer of TD learning with growing value targets.
nn::Sequential NormMlp(int64_t in, int hidden, int64_t out) {
  auto ln = [hidden] { return nn::LayerNorm(nn::LayerNormOptions({hidden})); };
  return nn::Sequential(nn::Linear(in, hidden), ln(), nn::ReLU(), nn::Linear(hidden, hidden), ln(), nn::ReLU(),
                        nn::Linear(hidden, out));
}

struct ActorImpl : nn::Module {
  nn::Sequential trunk, policy;
  ActorImpl(int64_t repr_dim, int action_dim, const DrQV2Config& c) {
    trunk = register_module("trunk", Trunk(repr_dim, c.feature_dim));
    policy = register_module("policy", Mlp(c.feature_dim, c.hidden_dim, action_dim));
  }
  Tensor forward(const Tensor& z) { return torch::tanh(preactivation(z)); }  // the mean
  Tensor preactivation(const Tensor& z) { return policy->forward(trunk->forward(z)); }  // before the tanh
};
TORCH_MODULE(Actor);

struct CriticImpl : nn::Module {
  nn::Sequential trunk, q1, q2;
  CriticImpl(int64_t repr_dim, int action_dim, const DrQV2Config& c) {
    trunk = register_module("trunk", Trunk(repr_dim, c.feature_dim));
    auto head = c.critic_layernorm ? NormMlp : Mlp;
    q1 = register_module("q1", head(c.feature_dim + action_dim, c.hidden_dim, 1));
    q2 = register_module("q2", head(c.feature_dim + action_dim, c.hidden_dim, 1));
  }
  std::pair<Tensor, Tensor> forward(const Tensor& z, const Tensor& action) {
    Tensor ha = torch::cat({trunk->forward(z), action}, 1);
    return {q1->forward(ha), q2->forward(ha)};
  }
};
TORCH_MODULE(Critic);

// mean + clip(std * eps, +-clip), clamped to (-1, 1) with a straight-through gradient (TruncatedNormal.sample).
Tensor ClippedSample(const Tensor& mu, double stddev, double clip, const Tensor& eps) {
  Tensor a = mu + (eps * stddev).clamp(-clip, clip);
  return a + (a.clamp(-1.0 + 1e-6, 1.0 - 1e-6) - a).detach();
}

void SetRequiresGrad(nn::Module& m, bool on) {
  for (auto& p : m.parameters()) p.requires_grad_(on);
}

// Global L2 norm of a module's gradients (after backward, before the optimizer step).
double GradNorm(const nn::Module& m) {
  double sq = 0;
  for (const auto& p : m.parameters())
    if (p.grad().defined()) sq += p.grad().pow(2).sum().item<double>();
  return std::sqrt(sq);
}

// Share of action components whose tanh output is within 0.01 of a bound: a saturated tanh has almost no
// gradient, so a policy stuck there learns slowly (one of the collapse candidates).
constexpr double kSaturated = 0.99;

}  // namespace

struct DrQV2::Impl {
  ObsSpec spec;
  int action_dim = 0;
  Schedule stddev;
  torch::Device device{torch::kCPU};
  std::string device_name;
  Rng rng;
  Encoder encoder{nullptr};  // pixels only; state observations go straight to the trunks
  Actor actor{nullptr};
  Critic critic{nullptr}, critic_target{nullptr};
  std::unique_ptr<torch::optim::Adam> encoder_opt, actor_opt, critic_opt;

  // Network input of `n` observations (state floats or NHWC uint8), on the device.
  Tensor Input(const float* state, const uint8_t* pixels, int64_t n) const {
    if (!spec.pixels())
      return torch::from_blob(const_cast<float*>(state), {n, spec.state_dim}, torch::kFloat).to(device);
    return torch::from_blob(const_cast<uint8_t*>(pixels), {n, spec.height, spec.width, spec.stacked_channels()},
                            torch::kUInt8)
        .to(device);
  }
  Tensor Encode(const Tensor& x) { return spec.pixels() ? encoder->forward(x) : x; }
  Tensor Noise(int64_t n) { return Normal({n, action_dim}, &rng).to(device); }
};

DrQV2::DrQV2(const DrQV2Config& cfg, const ObsSpec& spec, int action_dim, uint64_t seed)
    : cfg_(cfg), impl_(std::make_unique<Impl>()) {
  spec.Validate();
  if (action_dim <= 0) throw std::invalid_argument(fmt::format("DrQV2: action_dim {} must be positive", action_dim));
  Impl& m = *impl_;
  m.spec = spec;
  m.action_dim = action_dim;
  m.stddev = ParseSchedule(cfg.stddev_schedule, cfg.planned_agent_steps);
  m.rng.seed(seed);
  at::set_num_threads(cfg.threads);
  const bool cuda = torch::cuda::is_available();
  if (cfg.device == Device::kCuda && !cuda)
    throw std::runtime_error("rl.device=cuda, but the linked libtorch has no usable CUDA device");
  m.device = (cfg.device == Device::kCuda || (cfg.device == Device::kAuto && cuda)) ? torch::Device(torch::kCUDA)
                                                                                    : torch::Device(torch::kCPU);
  m.device_name = m.device.is_cuda() ? "cuda" : "cpu";
  int64_t repr_dim = spec.state_dim;
  if (spec.pixels()) {
    m.encoder = Encoder(spec.stacked_channels(), spec.height, spec.width);
    InitWeights(*m.encoder, &m.rng);
    repr_dim = m.encoder->repr_dim;
  }
  m.actor = Actor(repr_dim, action_dim, cfg);
  m.critic = Critic(repr_dim, action_dim, cfg);
  m.critic_target = Critic(repr_dim, action_dim, cfg);
  InitWeights(*m.actor, &m.rng);
  InitWeights(*m.critic, &m.rng);
  {
    torch::NoGradGuard g;
    auto src = m.critic->parameters(), dst = m.critic_target->parameters();
    for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  }
  SetRequiresGrad(*m.critic_target, false);
  if (m.encoder) m.encoder->to(m.device);
  m.actor->to(m.device);
  m.critic->to(m.device);
  m.critic_target->to(m.device);
  auto adam = [&](nn::Module& mod) {
    return std::make_unique<torch::optim::Adam>(mod.parameters(), torch::optim::AdamOptions(cfg.lr));
  };
  if (m.encoder) m.encoder_opt = adam(*m.encoder);
  m.actor_opt = adam(*m.actor);
  m.critic_opt = adam(*m.critic);
}

DrQV2::~DrQV2() = default;

double DrQV2::StddevAt(int64_t step) const { return impl_->stddev.At(step); }

bool DrQV2::CudaAvailable() { return torch::cuda::is_available(); }

std::vector<float> DrQV2::Act(const float* state, const uint8_t* pixels, int64_t step, bool eval) {
  Impl& m = *impl_;
  std::vector<float> a(m.action_dim);
  if (!eval && step < cfg_.num_expl_steps) {  // uniform exploration: no network call needed
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (float& v : a) v = u(m.rng);
    return a;
  }
  torch::NoGradGuard no_grad;
  Tensor mu = m.actor->forward(m.Encode(m.Input(state, pixels, 1)));
  if (!eval) mu = (mu + m.Noise(1) * StddevAt(step)).clamp(-1.0, 1.0);  // no noise clip while acting
  mu = mu.to(torch::kCPU).contiguous();
  std::copy_n(mu.data_ptr<float>(), m.action_dim, a.begin());
  return a;
}

Metrics DrQV2::Update(const Batch& b, int64_t step) {
  Impl& m = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  const int64_t n = b.size;
  Tensor obs = m.Input(b.obs_state.data(), b.obs_pixels.data(), n);
  Tensor next = m.Input(b.next_state.data(), b.next_pixels.data(), n);
  Tensor action = torch::from_blob(const_cast<float*>(b.action.data()), {n, m.action_dim}).to(m.device);
  Tensor reward = torch::from_blob(const_cast<float*>(b.reward.data()), {n, 1}).to(m.device);
  Tensor discount = torch::from_blob(const_cast<float*>(b.discount.data()), {n, 1}).to(m.device);
  const double std_now = StddevAt(step);
  const auto t1 = std::chrono::steady_clock::now();

  // Critic and encoder: clipped double-Q target from the target critic; the encoder learns only here.
  Tensor z = m.Encode(obs);
  Tensor target;
  {
    torch::NoGradGuard no_grad;
    Tensor nz = m.Encode(next);
    Tensor next_action = ClippedSample(m.actor->forward(nz), std_now, cfg_.stddev_clip, m.Noise(n));
    auto [tq1, tq2] = m.critic_target->forward(nz, next_action);
    target = reward + discount * torch::min(tq1, tq2);
  }
  auto [q1, q2] = m.critic->forward(z, action);
  Tensor critic_loss = torch::mse_loss(q1, target) + torch::mse_loss(q2, target);
  if (m.encoder_opt) m.encoder_opt->zero_grad();
  m.critic_opt->zero_grad();
  critic_loss.backward();
  const double critic_grad_norm = GradNorm(*m.critic);
  m.critic_opt->step();
  if (m.encoder_opt) m.encoder_opt->step();

  // Actor on detached features; the critic is frozen so its weights get no (discarded) gradients. With
  // rl.actor_update_every k > 1 the actor steps on every k-th update only (TD3's delayed policy updates).
  Metrics out;
  // The update's index follows from the agent step (one update every update_every_steps), so a resumed cell keeps
  // the phase.
  if ((step / cfg_.update_every_steps) % cfg_.actor_update_every == 0) {
    Tensor zd = z.detach();
    Tensor policy_pre = m.actor->preactivation(zd);
    Tensor policy_mean = torch::tanh(policy_pre);
    Tensor policy_action = ClippedSample(policy_mean, std_now, cfg_.stddev_clip, m.Noise(n));
    SetRequiresGrad(*m.critic, false);
    auto [pq1, pq2] = m.critic->forward(zd, policy_action);
    Tensor actor_loss = -torch::min(pq1, pq2).mean();
    // Optional pull of the pre-tanh mean toward 0 (methods/rl/README.md "Diagnostics"): a saturated tanh passes
    // almost no gradient, so without it a policy pinned to the action bounds cannot follow a changing critic.
    if (cfg_.actor_preact_reg > 0) actor_loss = actor_loss + cfg_.actor_preact_reg * policy_pre.pow(2).sum(1).mean();
    m.actor_opt->zero_grad();
    actor_loss.backward();
    out["rl.actor_grad_norm"] = GradNorm(*m.actor);
    m.actor_opt->step();
    SetRequiresGrad(*m.critic, true);
    out["rl.actor_loss"] = actor_loss.item<double>();
    out["rl.actor_saturation"] = (policy_mean.detach().abs() > kSaturated).to(torch::kFloat).mean().item<double>();
  }

  // Polyak averaging of the target critic.
  {
    torch::NoGradGuard no_grad;
    auto src = m.critic->parameters(), dst = m.critic_target->parameters();
    for (size_t i = 0; i < src.size(); ++i) dst[i].mul_(1.0 - cfg_.critic_tau).add_(src[i], cfg_.critic_tau);
  }
  const auto t2 = std::chrono::steady_clock::now();
  out["rl.critic_loss"] = critic_loss.item<double>();
  out["rl.critic_q"] = q1.mean().item<double>();
  out["rl.critic_target"] = target.mean().item<double>();
  out["rl.critic_target_max"] = target.max().item<double>();
  out["rl.td_error"] = (q1 - target).abs().mean().item<double>();
  out["rl.critic_grad_norm"] = critic_grad_norm;
  out["rl.stddev"] = std_now;
  out["time.update_prep_s"] = Seconds(t0, t1);
  out["time.update_nn_s"] = Seconds(t1, t2);
  return out;
}

double DrQV2::Value(const float* state, const uint8_t* pixels, const std::vector<float>& action) {
  Impl& m = *impl_;
  if (static_cast<int>(action.size()) != m.action_dim)
    throw std::invalid_argument(fmt::format("DrQV2::Value: action has {} values, expected {}", action.size(), m.action_dim));
  torch::NoGradGuard no_grad;
  Tensor a = torch::from_blob(const_cast<float*>(action.data()), {1, m.action_dim}).to(m.device);
  auto [q1, q2] = m.critic->forward(m.Encode(m.Input(state, pixels, 1)), a);
  return torch::min(q1, q2).item<double>();
}

namespace {
template <typename Opt>
void SaveOpt(torch::serialize::OutputArchive* ar, const std::string& key, const Opt& opt) {
  torch::serialize::OutputArchive sub;
  opt.save(sub);
  ar->write(key, sub);
}
template <typename Opt>
void LoadOpt(torch::serialize::InputArchive* ar, const std::string& key, Opt* opt) {
  torch::serialize::InputArchive sub;
  ar->read(key, sub);
  opt->load(sub);
}
void SaveModule(torch::serialize::OutputArchive* ar, const std::string& key, const nn::Module& mod) {
  torch::serialize::OutputArchive sub;
  mod.save(sub);
  ar->write(key, sub);
}
void LoadModule(torch::serialize::InputArchive* ar, const std::string& key, nn::Module* mod) {
  torch::serialize::InputArchive sub;
  ar->read(key, sub);
  mod->load(sub);
}
}  // namespace

void DrQV2::Save(const std::string& path) const {
  const Impl& m = *impl_;
  torch::serialize::OutputArchive ar;
  if (m.encoder) {
    SaveModule(&ar, "encoder", *m.encoder);
    SaveOpt(&ar, "encoder_opt", *m.encoder_opt);
  }
  SaveModule(&ar, "actor", *m.actor);
  SaveModule(&ar, "critic", *m.critic);
  SaveModule(&ar, "critic_target", *m.critic_target);
  SaveOpt(&ar, "actor_opt", *m.actor_opt);
  SaveOpt(&ar, "critic_opt", *m.critic_opt);
  std::ostringstream rng;
  rng << m.rng;
  ar.write("rng", c10::IValue(rng.str()));
  ar.write("spec", c10::IValue(m.spec.ToString() + fmt::format(" action {}", m.action_dim)));
  ar.save_to(path);
}

void DrQV2::Load(const std::string& path) {
  Impl& m = *impl_;
  torch::serialize::InputArchive ar;
  ar.load_from(path, m.device);
  c10::IValue spec, rng;
  ar.read("spec", spec);
  const std::string want = m.spec.ToString() + fmt::format(" action {}", m.action_dim);
  if (spec.toStringRef() != want)
    throw std::runtime_error(fmt::format("checkpoint '{}' is for {}, this agent is {}", path, spec.toStringRef(), want));
  if (m.encoder) {
    LoadModule(&ar, "encoder", m.encoder.ptr().get());
    LoadOpt(&ar, "encoder_opt", m.encoder_opt.get());
  }
  LoadModule(&ar, "actor", m.actor.ptr().get());
  LoadModule(&ar, "critic", m.critic.ptr().get());
  LoadModule(&ar, "critic_target", m.critic_target.ptr().get());
  SetRequiresGrad(*m.critic_target, false);
  LoadOpt(&ar, "actor_opt", m.actor_opt.get());
  LoadOpt(&ar, "critic_opt", m.critic_opt.get());
  ar.read("rng", rng);
  std::istringstream in(rng.toStringRef());
  in >> m.rng;
}

int64_t DrQV2::parameter_count() const {
  int64_t n = 0;
  auto count = [&n](const nn::Module& mod) {
    for (const auto& p : mod.parameters()) n += p.numel();
  };
  if (impl_->encoder) count(*impl_->encoder);
  count(*impl_->actor);
  count(*impl_->critic);
  return n;
}

const std::string& DrQV2::device_name() const { return impl_->device_name; }

}  // namespace methods::rl

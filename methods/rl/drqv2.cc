#include "methods/rl/drqv2.h"

#include <fmt/format.h>
#include <torch/cuda.h>
#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "methods/rl/drqv2_flat.h"
#include "methods/rl/drqv2_mlp.h"
#include "methods/rl/schedule.h"

namespace methods::rl {
namespace {

using torch::Tensor;
namespace nn = torch::nn;

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// N(0, 1) noise from the agent's own generator (so runs are reproducible and checkpointable), into `t` (a CPU
// float tensor): row-major, with a fresh distribution per call.
void FillNormal(Tensor t, Rng* rng) {
  std::normal_distribution<float> dist(0.0f, 1.0f);
  float* p = t.data_ptr<float>();
  for (int64_t i = 0, n = t.numel(); i < n; ++i) p[i] = dist(*rng);
}
Tensor Normal(std::vector<int64_t> shape, Rng* rng) {
  Tensor t = torch::empty(shape, torch::kFloat);
  FillNormal(t, rng);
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
  // NHWC uint8 viewed as NCHW with channels-last strides: 2x faster convolutions (methods/rl/README.md, detail 4).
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
  Tensor forward(const Tensor& z) { return torch::tanh(policy->forward(trunk->forward(z))); }  // the mean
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

// Into `a`: mean + clip(std * eps, +-clip), clamped to (-1, 1) with a straight-through gradient
// (TruncatedNormal.sample): the value a + (clamp(a) - a), computed as the autograd expression would; the gradient
// is the identity, so the update passes dLoss/da to dLoss/dmu unchanged. Overwrites eps and `scratch`.
void ClippedSampleInto(const Tensor& mu, double stddev, double clip, Tensor eps, Tensor scratch, Tensor a) {
  eps.mul_(stddev).clamp_(-clip, clip);
  at::add_out(a, mu, eps);
  at::clamp_out(scratch, a, -1.0 + 1e-6, 1.0 - 1e-6);
  scratch.sub_(a);
  a.add_(scratch);
}

// Flat layout of trunk + K heads: the trunk's parameters, then the heads' interleaved (q1.0.weight,
// q2.0.weight, q1.0.bias, q2.0.bias, ...), so each layer of all heads is one contiguous block.
std::vector<Tensor> Layout(const nn::Sequential& trunk, const std::vector<nn::Sequential>& heads) {
  std::vector<Tensor> out = trunk->parameters();
  std::vector<std::vector<Tensor>> per_head;
  for (const auto& h : heads) per_head.push_back(h->parameters());
  for (size_t i = 0; i < per_head[0].size(); ++i)
    for (const auto& p : per_head) out.push_back(p[i]);
  return out;
}

// The blocks of a trunk + K heads network (Actor or Critic) as views of `buf`, a buffer in Layout() order. Each
// head's parameters in Sequential order: w1 b1 w2 b2 w3 b3, or with LayerNorm (NormMlp) w1 b1 ln1_w ln1_b w2 b2
// ln2_w ln2_b w3 b3; the trunk's four come first.
struct NetView {
  TrunkParams trunk;
  HeadsParams heads;
};
NetView MakeNetView(const FlatParams& f, const Tensor& buf, int64_t k, int64_t in, int64_t hidden, int64_t out,
                    bool layernorm, double ln_eps) {
  NetView v;
  v.trunk = {f.View(buf, 0), f.View(buf, 1), f.View(buf, 2), f.View(buf, 3), ln_eps};
  HeadsParams& h = v.heads;
  h.k = k;
  int64_t i = 0;  // position of the next parameter within a head
  auto next = [&](std::vector<int64_t> sizes) { return f.Span(buf, 4 + k * i++, k, sizes); };
  h.w1 = next({k * hidden, in});
  h.b1 = next({k * hidden});
  if (layernorm) {
    h.ln1_w = next({k, hidden});
    h.ln1_b = next({k, hidden});
  }
  h.w2 = next({k, hidden, hidden});
  h.b2 = next({k, hidden});
  if (layernorm) {
    h.ln2_w = next({k, hidden});
    h.ln2_b = next({k, hidden});
  }
  h.w3 = next({k, out, hidden});
  h.b3 = next({k, out});
  h.ln_eps = ln_eps;
  return v;
}

// Activations and scratch of one update, sized for one batch size (reallocated when it changes).
struct Workspace {
  int64_t batch = 0;
  TrunkActs actor_trunk;   // t: the actor trunk's output [B, F]
  HeadsActs actor_heads;   // y: pre-tanh mean [B, A]
  Tensor mu;               // actor mean [B, A]
  Tensor action;           // sampled action [B, A] (target action, then policy action)
  Tensor scratch, dmu;     // [B, A]
  Tensor noise_cpu, noise; // N(0,1) draws [B, A] (noise is noise_cpu on CPU)
  Tensor critic_x;         // heads' input [B, F + A]: the critic trunk's output, then the action
  TrunkActs critic_trunk;  // t: critic_x[:, :F]
  HeadsActs critic_heads;  // y: [B, 2] = (Q1, Q2)
  Tensor dq;               // dLoss/d(Q1, Q2) [B, 2]
  Tensor dt;               // dLoss/d(trunk output) [B, F]
  Tensor da;               // dLoss/d(policy action) [B, A]
  Tensor dz;               // dLoss/d(encoder output) [B, repr_dim], pixels only
};

// Share of action components whose tanh output is within 0.01 of a bound: a saturated tanh has almost no
// gradient, so a policy stuck there learns slowly (one of the collapse candidates).
constexpr double kSaturated = 0.99;

}  // namespace

struct DrQV2::Impl {
  ObsSpec spec;
  int action_dim = 0;
  int64_t repr_dim = 0;
  Schedule stddev;
  torch::Device device{torch::kCPU};
  std::string device_name;
  Rng rng;
  Encoder encoder{nullptr};  // pixels only; state observations go straight to the trunks
  Actor actor{nullptr};
  Critic critic{nullptr}, critic_target{nullptr};
  // The MLPs' parameters live in flat buffers (the modules' parameters are views of them); Adam runs on those.
  std::unique_ptr<FlatParams> actor_flat, critic_flat, target_flat;
  std::unique_ptr<FlatAdam> actor_adam, critic_adam;
  NetView actor_p, actor_g, critic_p, critic_g, target_p;  // values and gradients, as layer blocks
  std::unique_ptr<torch::optim::Adam> encoder_opt;
  // torch's Adam over the module parameters, used only to read and write checkpoints in its format.
  std::unique_ptr<torch::optim::Adam> actor_opt, critic_opt;
  Workspace ws;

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
  // ws.noise <- N(0, 1) from the agent's generator (the draws Noise(batch) would make).
  void DrawNoise() {
    FillNormal(ws.noise_cpu, &rng);
    if (!ws.noise.is_same(ws.noise_cpu)) ws.noise.copy_(ws.noise_cpu);
  }

  void Flatten(const DrQV2Config& cfg);
  void EnsureWorkspace(int64_t batch, const DrQV2Config& cfg);
  void ActorMean(const Tensor& z);
  void CriticQ(const NetView& p, const Tensor& z, const Tensor& action);
  Tensor Target(const Tensor& next, const Tensor& reward, const Tensor& discount, double std_now, double clip);
  void UpdateCritic(const Tensor& z, const Tensor& action, const Tensor& target, Metrics* out);
  void UpdateActor(const Tensor& zd, double std_now, const DrQV2Config& cfg, Metrics* out);
};

// Moves the actor's, critic's and target critic's parameters into flat buffers and builds the block views.
void DrQV2::Impl::Flatten(const DrQV2Config& cfg) {
  const double eps = nn::LayerNormOptions({cfg.feature_dim}).eps();
  actor_flat = std::make_unique<FlatParams>(Layout(actor->trunk, {actor->policy}));
  critic_flat = std::make_unique<FlatParams>(Layout(critic->trunk, {critic->q1, critic->q2}));
  target_flat = std::make_unique<FlatParams>(Layout(critic_target->trunk, {critic_target->q1, critic_target->q2}));
  const int64_t f = cfg.feature_dim, h = cfg.hidden_dim;
  const bool ln = cfg.critic_layernorm;
  actor_p = MakeNetView(*actor_flat, actor_flat->data(), 1, f, h, action_dim, false, eps);
  actor_g = MakeNetView(*actor_flat, actor_flat->grad(), 1, f, h, action_dim, false, eps);
  critic_p = MakeNetView(*critic_flat, critic_flat->data(), 2, f + action_dim, h, 1, ln, eps);
  critic_g = MakeNetView(*critic_flat, critic_flat->grad(), 2, f + action_dim, h, 1, ln, eps);
  target_p = MakeNetView(*target_flat, target_flat->data(), 2, f + action_dim, h, 1, ln, eps);
  actor_adam = std::make_unique<FlatAdam>(actor_flat.get(), cfg.lr);
  critic_adam = std::make_unique<FlatAdam>(critic_flat.get(), cfg.lr);
}

void DrQV2::Impl::EnsureWorkspace(int64_t b, const DrQV2Config& cfg) {
  if (ws.batch == b) return;
  const int64_t f = cfg.feature_dim;
  const auto opt = torch::TensorOptions().dtype(torch::kFloat).device(device);
  const int64_t h = actor_p.heads.w2.size(1), a = action_dim;
  ws = Workspace{};
  ws.batch = b;
  ws.actor_trunk = MakeTrunkActs(b, f, opt, torch::empty({b, f}, opt));
  ws.actor_heads = MakeHeadsActs(b, 1, h, a, false, opt);
  for (Tensor* t : {&ws.mu, &ws.action, &ws.scratch, &ws.dmu, &ws.da}) *t = torch::empty({b, a}, opt);
  ws.noise_cpu = torch::empty({b, a}, torch::kFloat);
  ws.noise = device.is_cpu() ? ws.noise_cpu : torch::empty({b, a}, opt);
  ws.critic_x = torch::empty({b, f + a}, opt);
  ws.critic_trunk = MakeTrunkActs(b, f, opt, ws.critic_x.narrow(1, 0, f));
  ws.critic_heads = MakeHeadsActs(b, 2, h, 1, cfg.critic_layernorm, opt);
  ws.dq = torch::empty({b, 2}, opt);
  ws.dt = torch::empty({b, f}, opt);
  if (spec.pixels()) ws.dz = torch::empty({b, repr_dim}, opt);
}

// ws.mu <- the actor's mean on features z; keeps the activations for the actor's backward.
void DrQV2::Impl::ActorMean(const Tensor& z) {
  TrunkForward(actor_p.trunk, z, &ws.actor_trunk);
  HeadsForward(actor_p.heads, ws.actor_trunk.t, &ws.actor_heads);
  at::tanh_out(ws.mu, ws.actor_heads.y);
}

// ws.critic_heads.y <- (Q1, Q2) of critic `p` on (z, action); keeps the activations for the backward.
void DrQV2::Impl::CriticQ(const NetView& p, const Tensor& z, const Tensor& action) {
  TrunkForward(p.trunk, z, &ws.critic_trunk);
  ws.critic_x.narrow(1, ws.critic_trunk.t.size(1), action_dim).copy_(action);
  HeadsForward(p.heads, ws.critic_x, &ws.critic_heads);
}

// Clipped double-Q target y = R + D min(Q1', Q2')(z', a') from the target critic, a' from the actor with
// clipped noise; z' is the online encoder's output (no target encoder in DrQ-v2).
Tensor DrQV2::Impl::Target(const Tensor& next, const Tensor& reward, const Tensor& discount, double std_now,
                           double clip) {
  Tensor nz = Encode(next);
  ActorMean(nz);
  DrawNoise();
  ClippedSampleInto(ws.mu, std_now, clip, ws.noise, ws.scratch, ws.action);
  CriticQ(target_p, nz, ws.action);
  const Tensor& q = ws.critic_heads.y;
  return reward + discount * torch::min(q.narrow(1, 0, 1), q.narrow(1, 1, 1));
}

// Critic step: L = MSE(Q1, y) + MSE(Q2, y) on (z, a); gradients by hand into the flat buffer, then Adam.
// Pixels: dL/dz goes through the encoder's autograd graph, and the encoder takes its Adam step (it learns only
// from this loss).
void DrQV2::Impl::UpdateCritic(const Tensor& z, const Tensor& action, const Tensor& target, Metrics* out) {
  const Tensor zd = z.detach();
  CriticQ(critic_p, zd, action);
  const Tensor& q = ws.critic_heads.y;
  const Tensor q1 = q.narrow(1, 0, 1), q2 = q.narrow(1, 1, 1);
  const Tensor loss = torch::mse_loss(q1, target) + torch::mse_loss(q2, target);
  at::sub_out(ws.dq, q, target);
  ws.dq.mul_(2.0 / static_cast<double>(q.size(0)));  // mse_loss's gradient, each head
  HeadsBackward(critic_p.heads, ws.critic_x, ws.dq, &ws.critic_heads, &critic_g.heads, ws.dt, 0);
  TrunkBackward(critic_p.trunk, zd, ws.dt, &ws.critic_trunk, &critic_g.trunk, spec.pixels() ? ws.dz : Tensor());
  (*out)["rl.critic_loss"] = loss.item<double>();
  (*out)["rl.critic_q"] = q1.mean().item<double>();
  (*out)["rl.critic_target"] = target.mean().item<double>();
  (*out)["rl.critic_target_max"] = target.max().item<double>();
  (*out)["rl.td_error"] = (q1 - target).abs().mean().item<double>();
  (*out)["rl.critic_grad_norm"] = critic_adam->Step();
  if (spec.pixels()) {
    encoder_opt->zero_grad();
    {
      torch::AutoGradMode grad_on(true);
      z.backward(ws.dz);
    }
    double sq = 0;
    for (const auto& p : encoder->parameters()) sq += p.grad().pow(2).sum().item<double>();
    (*out)["rl.encoder_grad_norm"] = std::sqrt(sq);
    encoder_opt->step();
  }
}

// Actor step on detached features: L = -mean(min(Q1, Q2)(zd, a~)) + reg * mean(sum_i u_i^2) with the just-updated
// critic, a~ = the clipped noisy policy action, u the pre-tanh mean, reg = rl.actor_preact_reg (methods/rl/README.md
// "Learning stability": a saturated tanh passes almost no gradient). Only dL/da~ is taken through the critic (its
// weights are not trained by this loss).
void DrQV2::Impl::UpdateActor(const Tensor& zd, double std_now, const DrQV2Config& cfg, Metrics* out) {
  ActorMean(zd);
  DrawNoise();
  ClippedSampleInto(ws.mu, std_now, cfg.stddev_clip, ws.noise, ws.scratch, ws.action);
  CriticQ(critic_p, zd, ws.action);
  const Tensor& q = ws.critic_heads.y;
  const Tensor q1 = q.narrow(1, 0, 1), q2 = q.narrow(1, 1, 1);
  const Tensor& u = ws.actor_heads.y;
  Tensor loss = -torch::min(q1, q2).mean();
  if (cfg.actor_preact_reg > 0) loss = loss + cfg.actor_preact_reg * u.pow(2).sum(1).mean();
  (*out)["rl.actor_loss"] = loss.item<double>();
  (*out)["rl.actor_saturation"] = (ws.mu.abs() > kSaturated).to(torch::kFloat).mean().item<double>();
  // Gradient of -mean(min(Q1, Q2)): -1/B to the smaller head, split in halves on ties (as torch's min backward).
  const Tensor w1 = (q1 < q2).to(torch::kFloat) + 0.5 * (q1 == q2).to(torch::kFloat);
  const double g = -1.0 / static_cast<double>(q.size(0));
  ws.dq.narrow(1, 0, 1).copy_(w1 * g);
  ws.dq.narrow(1, 1, 1).copy_((1 - w1) * g);
  const int64_t f = ws.critic_trunk.t.size(1);
  HeadsBackward(critic_p.heads, ws.critic_x, ws.dq, &ws.critic_heads, nullptr, ws.da, f);
  // Straight-through sample: dL/dmu = dL/da~; then through the actor's tanh, heads and trunk.
  at::tanh_backward_out(ws.dmu, ws.da, ws.mu);
  if (cfg.actor_preact_reg > 0) ws.dmu.add_(u, 2.0 * cfg.actor_preact_reg / static_cast<double>(q.size(0)));
  HeadsBackward(actor_p.heads, ws.actor_trunk.t, ws.dmu, &ws.actor_heads, &actor_g.heads, ws.dt, 0);
  TrunkBackward(actor_p.trunk, zd, ws.dt, &ws.actor_trunk, &actor_g.trunk, Tensor());
  (*out)["rl.actor_grad_norm"] = actor_adam->Step();
}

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
  m.repr_dim = spec.state_dim;
  if (spec.pixels()) {
    m.encoder = Encoder(spec.stacked_channels(), spec.height, spec.width);
    InitWeights(*m.encoder, &m.rng);
    m.repr_dim = m.encoder->repr_dim;
  }
  m.actor = Actor(m.repr_dim, action_dim, cfg);
  m.critic = Critic(m.repr_dim, action_dim, cfg);
  m.critic_target = Critic(m.repr_dim, action_dim, cfg);
  InitWeights(*m.actor, &m.rng);
  InitWeights(*m.critic, &m.rng);
  {
    torch::NoGradGuard g;
    auto src = m.critic->parameters(), dst = m.critic_target->parameters();
    for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  }
  if (m.encoder) m.encoder->to(m.device);
  m.actor->to(m.device);
  m.critic->to(m.device);
  m.critic_target->to(m.device);
  m.Flatten(cfg);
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

std::string DrQV2::GemmBackend() { return MlpGemmBackend(); }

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

// DrQ-v2's update (methods/rl/README.md, "The update"): critic (+ encoder) step, actor step with the updated
// critic, Polyak step of the target critic. The MLPs' gradients are computed by hand (drqv2_mlp.h).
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
  m.EnsureWorkspace(n, cfg_);
  const auto t1 = std::chrono::steady_clock::now();

  Metrics out;
  Tensor z = m.Encode(obs);  // pixels: keeps the encoder's graph for the critic's gradient
  torch::NoGradGuard no_grad;
  const Tensor target = m.Target(next, reward, discount, std_now, cfg_.stddev_clip);
  m.UpdateCritic(z, action, target, &out);
  // With rl.actor_update_every k > 1 the actor steps on every k-th update only (TD3's delayed policy updates); the
  // update's index follows from the agent step (one update every update_every_steps), so a resumed cell keeps the
  // phase.
  if ((step / cfg_.update_every_steps) % cfg_.actor_update_every == 0)
    m.UpdateActor(z.detach(), std_now, cfg_, &out);
  PolyakUpdate(*m.critic_flat, m.target_flat.get(), cfg_.critic_tau);
  const auto t2 = std::chrono::steady_clock::now();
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
  Impl& m = *impl_;
  torch::serialize::OutputArchive ar;
  if (m.encoder) {
    SaveModule(&ar, "encoder", *m.encoder);
    SaveOpt(&ar, "encoder_opt", *m.encoder_opt);
  }
  SaveModule(&ar, "actor", *m.actor);
  SaveModule(&ar, "critic", *m.critic);
  SaveModule(&ar, "critic_target", *m.critic_target);
  // The flat Adam states in torch::optim::Adam's format: checkpoints read and write as before flat buffers.
  m.actor_adam->ExportState(m.actor_opt.get());
  m.critic_adam->ExportState(m.critic_opt.get());
  SaveOpt(&ar, "actor_opt", *m.actor_opt);
  SaveOpt(&ar, "critic_opt", *m.critic_opt);
  m.actor_opt->state().clear();
  m.critic_opt->state().clear();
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
  // Module::load gives the parameters new storage: copy them back into the flat buffers.
  LoadModule(&ar, "actor", m.actor.ptr().get());
  LoadModule(&ar, "critic", m.critic.ptr().get());
  LoadModule(&ar, "critic_target", m.critic_target.ptr().get());
  m.actor_flat->Rebind();
  m.critic_flat->Rebind();
  m.target_flat->Rebind();
  LoadOpt(&ar, "actor_opt", m.actor_opt.get());
  LoadOpt(&ar, "critic_opt", m.critic_opt.get());
  m.actor_adam->ImportState(*m.actor_opt);
  m.critic_adam->ImportState(*m.critic_opt);
  m.actor_opt->state().clear();
  m.critic_opt->state().clear();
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

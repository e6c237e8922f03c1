// The learner's hand-written DrQ-v2 update against a plain libtorch one (autograd, nn::Linear, nn::LayerNorm,
// torch::optim::Adam, per-parameter Polyak averaging) started from the same checkpoint, with the same batches and
// the same noise draws: losses, metrics, parameters and Adam moments must agree after one and after several
// updates, with each of the learner's options (pre-tanh penalty, delayed actor, LayerNorm critic heads), and a
// checkpoint written by the plain version must load into the learner and continue the same way.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <torch/torch.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "methods/rl/drqv2.h"
#include "methods/rl/replay.h"
#include "methods/rl/schedule.h"

namespace methods::rl {
namespace {

using torch::Tensor;
namespace nn = torch::nn;

constexpr double kRelTol = 1e-5;

// ---- The plain reference: modules named as in drqv2.cc, so checkpoints load by name. ----

struct RefEncoderImpl : nn::Module {
  nn::Sequential convs;
  RefEncoderImpl(int in_channels) {
    convs = register_module(
        "convs", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in_channels, 32, 3).stride(2)), nn::ReLU(),
                                nn::Conv2d(nn::Conv2dOptions(32, 32, 3)), nn::ReLU(),
                                nn::Conv2d(nn::Conv2dOptions(32, 32, 3)), nn::ReLU(),
                                nn::Conv2d(nn::Conv2dOptions(32, 32, 3)), nn::ReLU()));
  }
  Tensor forward(const Tensor& nhwc) {
    Tensor x = nhwc.permute({0, 3, 1, 2}).to(torch::kFloat).div_(255.0).sub_(0.5);
    return convs->forward(x).reshape({x.size(0), -1});
  }
};
TORCH_MODULE(RefEncoder);

nn::Sequential RefTrunk(int64_t in, int f) {
  return nn::Sequential(nn::Linear(in, f), nn::LayerNorm(nn::LayerNormOptions({f})), nn::Tanh());
}
nn::Sequential RefMlp(int64_t in, int h, int64_t out) {
  return nn::Sequential(nn::Linear(in, h), nn::ReLU(), nn::Linear(h, h), nn::ReLU(), nn::Linear(h, out));
}
nn::Sequential RefNormMlp(int64_t in, int h, int64_t out) {
  return nn::Sequential(nn::Linear(in, h), nn::LayerNorm(nn::LayerNormOptions({h})), nn::ReLU(), nn::Linear(h, h),
                        nn::LayerNorm(nn::LayerNormOptions({h})), nn::ReLU(), nn::Linear(h, out));
}

struct RefActorImpl : nn::Module {
  nn::Sequential trunk, policy;
  RefActorImpl(int64_t repr, int a, const DrQV2Config& c) {
    trunk = register_module("trunk", RefTrunk(repr, c.feature_dim));
    policy = register_module("policy", RefMlp(c.feature_dim, c.hidden_dim, a));
  }
  Tensor preactivation(const Tensor& z) { return policy->forward(trunk->forward(z)); }
};
TORCH_MODULE(RefActor);

struct RefCriticImpl : nn::Module {
  nn::Sequential trunk, q1, q2;
  RefCriticImpl(int64_t repr, int a, const DrQV2Config& c) {
    trunk = register_module("trunk", RefTrunk(repr, c.feature_dim));
    auto head = c.critic_layernorm ? RefNormMlp : RefMlp;
    q1 = register_module("q1", head(c.feature_dim + a, c.hidden_dim, 1));
    q2 = register_module("q2", head(c.feature_dim + a, c.hidden_dim, 1));
  }
  std::pair<Tensor, Tensor> forward(const Tensor& z, const Tensor& a) {
    Tensor h = torch::cat({trunk->forward(z), a}, 1);
    return {q1->forward(h), q2->forward(h)};
  }
};
TORCH_MODULE(RefCritic);

double GradNorm(nn::Module& m) {
  double sq = 0;
  for (const auto& p : m.parameters()) sq += p.grad().pow(2).sum().item<double>();
  return std::sqrt(sq);
}

void Polyak(nn::Module& target, nn::Module& src, double tau) {
  torch::NoGradGuard g;
  auto s = src.parameters(), d = target.parameters();
  for (size_t i = 0; i < s.size(); ++i) d[i].mul_(1.0 - tau).add_(s[i], tau);
}

class Reference {
 public:
  Reference(const DrQV2Config& cfg, const ObsSpec& spec, int action_dim)
      : cfg_(cfg), spec_(spec), action_dim_(action_dim), stddev_(ParseSchedule(cfg.stddev_schedule)) {
    int64_t repr = spec.state_dim;
    if (spec.pixels()) {
      encoder_ = RefEncoder(spec.stacked_channels());
      repr = encoder_->forward(torch::zeros({1, spec.height, spec.width, spec.stacked_channels()}, torch::kUInt8))
                 .size(1);
      encoder_opt_ = Adam(*encoder_);
    }
    actor_ = RefActor(repr, action_dim, cfg);
    critic_ = RefCritic(repr, action_dim, cfg);
    target_ = RefCritic(repr, action_dim, cfg);
    for (auto& p : target_->parameters()) p.requires_grad_(false);
    actor_opt_ = Adam(*actor_);
    critic_opt_ = Adam(*critic_);
  }

  // Modules, optimizers and RNG from a DrQV2 checkpoint (or one this class wrote).
  void Load(const std::string& path) {
    torch::serialize::InputArchive ar;
    ar.load_from(path);
    if (encoder_) {
      Read(&ar, "encoder", *encoder_);
      Read(&ar, "encoder_opt", *encoder_opt_);
    }
    Read(&ar, "actor", *actor_);
    Read(&ar, "critic", *critic_);
    Read(&ar, "critic_target", *target_);
    Read(&ar, "actor_opt", *actor_opt_);
    Read(&ar, "critic_opt", *critic_opt_);
    c10::IValue rng;
    ar.read("rng", rng);
    std::istringstream in(rng.toStringRef());
    in >> rng_;
  }
  void Save(const std::string& path) {
    torch::serialize::OutputArchive ar;
    if (encoder_) {
      Write(&ar, "encoder", *encoder_);
      Write(&ar, "encoder_opt", *encoder_opt_);
    }
    Write(&ar, "actor", *actor_);
    Write(&ar, "critic", *critic_);
    Write(&ar, "critic_target", *target_);
    Write(&ar, "actor_opt", *actor_opt_);
    Write(&ar, "critic_opt", *critic_opt_);
    std::ostringstream rng;
    rng << rng_;
    ar.write("rng", c10::IValue(rng.str()));
    ar.write("spec", c10::IValue(spec_.ToString() + fmt::format(" action {}", action_dim_)));
    ar.save_to(path);
  }

  // Every parameter by name ("critic.q1.2.weight") and every Adam moment and step by optimizer and parameter
  // position ("critic_opt.5.exp_avg"), so two references compare tensor by tensor.
  std::map<std::string, Tensor> NamedTensors() {
    std::map<std::string, Tensor> out;
    auto add = [&](const std::string& name, nn::Module& mod, torch::optim::Adam& opt) {
      for (const auto& it : mod.named_parameters()) out[name + "." + it.key()] = it.value().detach().clone();
      const auto& params = opt.param_groups().at(0).params();
      for (size_t i = 0; i < params.size(); ++i) {
        auto it = opt.state().find(c10::guts::to_string(params[i].unsafeGetTensorImpl()));
        if (it == opt.state().end()) continue;
        const auto& st = static_cast<const torch::optim::AdamParamState&>(*it->second);
        const std::string key = fmt::format("{}_opt.{}.", name, i);
        out[key + "exp_avg"] = st.exp_avg().clone();
        out[key + "exp_avg_sq"] = st.exp_avg_sq().clone();
        out[key + "step"] = torch::tensor(static_cast<double>(st.step()), torch::kDouble);
      }
    };
    if (encoder_) add("encoder", *encoder_, *encoder_opt_);
    add("actor", *actor_, *actor_opt_);
    add("critic", *critic_, *critic_opt_);
    for (const auto& it : target_->named_parameters())
      out["critic_target." + it.key()] = it.value().detach().clone();
    return out;
  }

  // DrQ-v2's update as the official code writes it (methods/rl/README.md, "The update"): the actor loss also
  // puts gradients on the critic, which the critic's zero_grad discards before its next step. The options as
  // config.h describes them: the actor steps when (step / update_every_steps) % actor_update_every == 0 (and only
  // then draws its noise), its loss adds actor_preact_reg * mean(sum u^2) of the pre-tanh mean u.
  Metrics Update(const Batch& b, int64_t step) {
    const int64_t n = b.size;
    Tensor obs = Input(b.obs_state, b.obs_pixels, n), next = Input(b.next_state, b.next_pixels, n);
    Tensor action = torch::from_blob(const_cast<float*>(b.action.data()), {n, action_dim_});
    Tensor reward = torch::from_blob(const_cast<float*>(b.reward.data()), {n, 1});
    Tensor discount = torch::from_blob(const_cast<float*>(b.discount.data()), {n, 1});
    const double s = stddev_.At(step);
    Metrics m;
    Tensor z = Encode(obs), target;
    {
      torch::NoGradGuard g;
      Tensor nz = Encode(next);
      auto [t1, t2] = target_->forward(nz, Sample(torch::tanh(actor_->preactivation(nz)), s, n));
      target = reward + discount * torch::min(t1, t2);
    }
    auto [q1, q2] = critic_->forward(z, action);
    Tensor lc = torch::mse_loss(q1, target) + torch::mse_loss(q2, target);
    if (encoder_opt_) encoder_opt_->zero_grad();
    critic_opt_->zero_grad();
    lc.backward();
    m["rl.critic_grad_norm"] = GradNorm(*critic_);
    if (encoder_) m["rl.encoder_grad_norm"] = GradNorm(*encoder_);
    critic_opt_->step();
    if (encoder_opt_) encoder_opt_->step();
    if ((step / cfg_.update_every_steps) % cfg_.actor_update_every == 0) {
      Tensor zd = z.detach();
      Tensor u = actor_->preactivation(zd), mu = torch::tanh(u);
      auto [p1, p2] = critic_->forward(zd, Sample(mu, s, n));
      Tensor la = -torch::min(p1, p2).mean() + cfg_.actor_preact_reg * u.pow(2).sum(1).mean();
      actor_opt_->zero_grad();
      la.backward();
      m["rl.actor_grad_norm"] = GradNorm(*actor_);
      actor_opt_->step();
      m["rl.actor_loss"] = la.item<double>();
      m["rl.actor_saturation"] = (mu.detach().abs() > 0.99).to(torch::kFloat).mean().item<double>();
    }
    Polyak(*target_, *critic_, cfg_.critic_tau);
    m["rl.critic_loss"] = lc.item<double>();
    m["rl.critic_q"] = q1.mean().item<double>();
    m["rl.critic_target"] = target.mean().item<double>();
    m["rl.critic_target_max"] = target.max().item<double>();
    m["rl.td_error"] = (q1 - target).abs().mean().item<double>();
    m["rl.stddev"] = s;
    return m;
  }

 private:
  std::unique_ptr<torch::optim::Adam> Adam(nn::Module& mod) {
    return std::make_unique<torch::optim::Adam>(mod.parameters(), torch::optim::AdamOptions(cfg_.lr));
  }
  template <typename T>
  static void Read(torch::serialize::InputArchive* ar, const std::string& key, T& obj) {
    torch::serialize::InputArchive sub;
    ar->read(key, sub);
    obj.load(sub);
  }
  template <typename T>
  static void Write(torch::serialize::OutputArchive* ar, const std::string& key, const T& obj) {
    torch::serialize::OutputArchive sub;
    obj.save(sub);
    ar->write(key, sub);
  }
  Tensor Input(const std::vector<float>& state, const std::vector<uint8_t>& px, int64_t n) const {
    if (!spec_.pixels()) return torch::from_blob(const_cast<float*>(state.data()), {n, spec_.state_dim});
    return torch::from_blob(const_cast<uint8_t*>(px.data()),
                            {n, spec_.height, spec_.width, spec_.stacked_channels()}, torch::kUInt8);
  }
  Tensor Encode(const Tensor& x) { return encoder_ ? encoder_->forward(x) : x; }
  // TruncatedNormal.sample: mu + clip(std * eps, +-c), clamped with a straight-through gradient.
  Tensor Sample(const Tensor& mu, double s, int64_t n) {
    std::normal_distribution<float> dist(0.0f, 1.0f);
    Tensor eps = torch::empty({n, action_dim_});
    for (int64_t i = 0; i < eps.numel(); ++i) eps.data_ptr<float>()[i] = dist(rng_);
    Tensor a = mu + (eps * s).clamp(-cfg_.stddev_clip, cfg_.stddev_clip);
    return a + (a.clamp(-1.0 + 1e-6, 1.0 - 1e-6) - a).detach();
  }

  DrQV2Config cfg_;
  ObsSpec spec_;
  int action_dim_;
  Schedule stddev_;
  Rng rng_;
  RefEncoder encoder_{nullptr};
  RefActor actor_{nullptr};
  RefCritic critic_{nullptr}, target_{nullptr};
  std::unique_ptr<torch::optim::Adam> encoder_opt_, actor_opt_, critic_opt_;
};

// ---- The tests. ----

DrQV2Config TestConfig() {
  DrQV2Config c;
  c.hidden_dim = 32;
  c.num_expl_steps = 0;
  c.device = Device::kCpu;
  c.stddev_schedule = "linear(1.0,0.1,100)";
  c.critic_layernorm = false;  // DrQ-v2's heads; the LayerNorm heads (the learner's default) have their own tests
  return c;
}

// A replay of random observations (states or frames) with rewards and some terminal steps.
void FillReplay(const ObsSpec& spec, int adim, ReplayBuffer* rb) {
  Rng rng(21);
  std::normal_distribution<float> n;
  Observation o{std::vector<float>(spec.state_dim), std::vector<uint8_t>(spec.frame_bytes())};
  auto fill = [&] {
    for (auto& v : o.state) v = n(rng);
    for (auto& v : o.frame) v = static_cast<uint8_t>(rng());
  };
  for (int e = 0; e < 6; ++e) {
    fill();
    rb->AddFirst(o);
    for (int t = 1; t <= 12; ++t) {
      fill();
      std::vector<float> a(adim);
      for (auto& v : a) v = std::tanh(n(rng));
      rb->Add(a, n(rng), /*terminated=*/e % 3 == 0 && t == 12, /*truncated=*/e % 3 != 0 && t == 12, o);
    }
  }
}

// Per test and process: ctest runs the cases of this file as parallel processes, which must not share files.
std::string TempPath(const std::string& name) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return (std::filesystem::temp_directory_path() /
          ("psl_rl_ref_" + test + "_" + std::to_string(::getpid()) + "_" + name + ".pt")).string();
}

void ExpectClose(const Tensor& got, const Tensor& want, const std::string& what) {
  ASSERT_TRUE(got.sizes().equals(want.sizes())) << what;
  const double scale = want.abs().max().item<double>();
  const double err = (got - want).abs().max().item<double>();
  EXPECT_LE(err, kRelTol * std::max(scale, 1e-6)) << what << ": max |diff| " << err << ", max |want| " << scale;
}

// Every metric of the reference within tolerance, and no learner metric the reference lacks (timings aside): an
// update without an actor step reports no actor metrics. The tolerance is relative to max(|value|, 0.1): means
// such as rl.critic_target sum terms of either sign (rewards ~ N(0, 1)), so their float rounding scales with the
// terms (0.1 to 1 here), not with the mean (seen: 2e-7 on a mean of -0.015 with LayerNorm heads).
void ExpectMetricsClose(const Metrics& got, const Metrics& want, int update) {
  for (const auto& [k, v] : want) {
    ASSERT_TRUE(got.count(k)) << "update " << update << ": the learner reports no " << k;
    EXPECT_NEAR(got.at(k), v, kRelTol * std::max(std::abs(v), 0.1)) << "update " << update << ", " << k;
  }
  for (const auto& [k, v] : got)
    EXPECT_TRUE(want.count(k) || k.rfind("time.", 0) == 0) << "update " << update << ": unexpected metric " << k;
}

struct Case {
  ObsSpec spec;
  int action_dim;
  int batch;
};

// Runs `updates` updates of the learner and the reference side by side from the learner's initial checkpoint, at
// agent steps 40, 40 + update_every_steps, ... (as the trainer calls them), comparing metrics every update and
// every tensor after the first and the last.
void RunSideBySide(const Case& c, int updates, const DrQV2Config& cfg = TestConfig()) {
  DrQV2 agent(cfg, c.spec, c.action_dim, 17);
  const std::string p0 = TempPath("initial"), p1 = TempPath("agent");
  agent.Save(p0);
  Reference ref(cfg, c.spec, c.action_dim);
  ref.Load(p0);
  ReplayBuffer rb(c.spec, c.action_dim, 400);
  FillReplay(c.spec, c.action_dim, &rb);
  Rng sample_rng(5);
  Batch b;
  for (int i = 0; i < updates; ++i) {
    rb.Sample(c.batch, 3, 0.99, c.spec.pixels() ? 2 : 0, &sample_rng, &b);
    const int64_t step = 40 + static_cast<int64_t>(i) * cfg.update_every_steps;
    const Metrics want = ref.Update(b, step);
    const Metrics got = agent.Update(b, step);
    ExpectMetricsClose(got, want, i);
    if (i == 0 || i == updates - 1) {
      agent.Save(p1);
      Reference snap(cfg, c.spec, c.action_dim);
      snap.Load(p1);
      const auto want_t = ref.NamedTensors(), got_t = snap.NamedTensors();
      ASSERT_EQ(got_t.size(), want_t.size());
      for (const auto& [name, t] : want_t) {
        ASSERT_TRUE(got_t.count(name)) << name;
        ExpectClose(got_t.at(name), t, fmt::format("after update {}: {}", i, name));
      }
    }
  }
  std::filesystem::remove(p0);
  std::filesystem::remove(p1);
}

TEST(DrQV2Reference, StateUpdateMatchesPlainAutogradAfterOneAndSeveralUpdates) {
  RunSideBySide({ObsSpec{9, 0, 0, 0, 1}, 3, 16}, 6);
}

TEST(DrQV2Reference, PixelUpdateMatchesPlainAutogradIncludingTheEncoder) {
  RunSideBySide({ObsSpec{0, 20, 20, 3, 2}, 2, 4}, 3);
}

// rl.actor_preact_reg: the penalty's gradient on the pre-tanh mean, in the actor's weights and its loss. A large
// weight, so that the penalty moves the weights as much as the critic does.
TEST(DrQV2Reference, PreTanhPenaltyMatchesPlainAutograd) {
  DrQV2Config cfg = TestConfig();
  cfg.actor_preact_reg = 0.5;
  RunSideBySide({ObsSpec{9, 0, 0, 0, 1}, 3, 16}, 4, cfg);
}

// rl.actor_update_every 2: the actor (and its noise draw) on updates 0, 2, 4 only; the critic on every update.
// Six updates: the last compared state follows an update without an actor step.
TEST(DrQV2Reference, DelayedActorMatchesPlainAutograd) {
  DrQV2Config cfg = TestConfig();
  cfg.actor_update_every = 2;
  RunSideBySide({ObsSpec{9, 0, 0, 0, 1}, 3, 16}, 6, cfg);
}

// rl.critic_layernorm: LayerNorm after each hidden Linear of both Q heads (gains and shifts trained, in the
// target critic and the checkpoint), in the critic step and in the actor's gradient through the critic.
TEST(DrQV2Reference, LayerNormCriticHeadsMatchPlainAutograd) {
  DrQV2Config cfg = TestConfig();
  cfg.critic_layernorm = true;
  RunSideBySide({ObsSpec{9, 0, 0, 0, 1}, 3, 16}, 6, cfg);
}

// All three options at once, on pixels (the encoder learns through the LayerNorm heads).
TEST(DrQV2Reference, AllOptionsTogetherOnPixelsMatchPlainAutograd) {
  DrQV2Config cfg = TestConfig();
  cfg.actor_preact_reg = 0.1;
  cfg.actor_update_every = 2;
  cfg.critic_layernorm = true;
  RunSideBySide({ObsSpec{0, 20, 20, 3, 2}, 2, 4}, 3, cfg);
}

// A checkpoint in the plain optimizers' format (torch::optim::Adam states, as files written before the update
// was hand-written) loads into the learner, and both continue alike.
TEST(DrQV2Reference, LoadsAPlainAdamCheckpointAndContinuesAlike) {
  const Case c{ObsSpec{9, 0, 0, 0, 1}, 3, 16};
  const DrQV2Config cfg = TestConfig();
  DrQV2 seed_agent(cfg, c.spec, c.action_dim, 3);
  const std::string p0 = TempPath("initial2"), p1 = TempPath("plain");
  seed_agent.Save(p0);
  Reference ref(cfg, c.spec, c.action_dim);
  ref.Load(p0);
  ReplayBuffer rb(c.spec, c.action_dim, 400);
  FillReplay(c.spec, c.action_dim, &rb);
  Rng sample_rng(8);
  Batch b;
  for (int i = 0; i < 4; ++i) {
    rb.Sample(c.batch, 3, 0.99, 0, &sample_rng, &b);
    ref.Update(b, i);
  }
  ref.Save(p1);
  DrQV2 agent(cfg, c.spec, c.action_dim, 999);  // other weights and RNG, all replaced by Load
  agent.Load(p1);
  for (int i = 4; i < 7; ++i) {
    rb.Sample(c.batch, 3, 0.99, 0, &sample_rng, &b);
    const Metrics want = ref.Update(b, i);
    ExpectMetricsClose(agent.Update(b, i), want, i);
  }
  std::filesystem::remove(p0);
  std::filesystem::remove(p1);
}

}  // namespace
}  // namespace methods::rl

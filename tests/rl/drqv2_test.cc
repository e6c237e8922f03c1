#include "methods/rl/drqv2.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace methods::rl {
namespace {

DrQV2Config SmallConfig() {
  DrQV2Config c;
  c.hidden_dim = 32;
  c.batch_size = 16;
  c.num_expl_steps = 0;
  c.device = Device::kCpu;
  return c;
}

// A replay of random-walk states with rewards, enough to sample from.
void FillStates(ReplayBuffer* rb, int episodes, int length, int dim, int adim) {
  Rng rng(11);
  std::normal_distribution<float> n;
  for (int e = 0; e < episodes; ++e) {
    Observation o{std::vector<float>(dim), {}};
    for (auto& v : o.state) v = n(rng);
    rb->AddFirst(o);
    for (int t = 1; t <= length; ++t) {
      std::vector<float> a(adim);
      for (auto& v : a) v = std::tanh(n(rng));
      for (auto& v : o.state) v += 0.1f * n(rng);
      rb->Add(a, o.state[0], false, t == length, o);
    }
  }
}

TEST(DrQV2, StateNetworkShapesAndActionRange) {
  const ObsSpec spec{10, 0, 0, 0, 1};
  DrQV2 agent(SmallConfig(), spec, 4, 1);
  // actor: 10*50+50 + 2*50 (LN) + 50*32+32 + 32*32+32 + 32*4+4; critic: trunk + 2 heads on 50+4 inputs, each
  // with a LayerNorm (2*32) after both hidden layers (rl.critic_layernorm, the default).
  const int64_t trunk = 10 * 50 + 50 + 100;
  const int64_t actor = trunk + (50 * 32 + 32) + (32 * 32 + 32) + (32 * 4 + 4);
  const int64_t head = (54 * 32 + 32) + (32 * 32 + 32) + (32 + 1) + 2 * (2 * 32);
  EXPECT_EQ(agent.parameter_count(), actor + trunk + 2 * head);
  DrQV2Config plain = SmallConfig();
  plain.critic_layernorm = false;  // DrQ-v2's heads
  EXPECT_EQ(DrQV2(plain, spec, 4, 1).parameter_count(), actor + trunk + 2 * (head - 2 * (2 * 32)));
  std::vector<float> s(10, 0.3f);
  for (bool eval : {true, false}) {
    const auto a = agent.Act(s.data(), nullptr, 100, eval);
    ASSERT_EQ(a.size(), 4u);
    for (float v : a) {
      EXPECT_GE(v, -1.f);
      EXPECT_LE(v, 1.f);
    }
  }
  EXPECT_EQ(agent.Act(s.data(), nullptr, 0, true), agent.Act(s.data(), nullptr, 5, true));  // eval is the mean
}

TEST(DrQV2, PixelEncoderIsPaperSizedAndUpdatesAtTinyBatch) {
  const ObsSpec spec{0, 84, 84, 3, 3};  // one wrist-like 84x84 RGB camera, stack 3
  DrQV2Config cfg = SmallConfig();
  cfg.batch_size = 2;
  DrQV2 agent(cfg, spec, 7, 2);
  const int64_t encoder = (9 * 9 * 32 + 32) + 3 * (32 * 9 * 32 + 32);
  const int64_t trunk = 32 * 35 * 35 * 50 + 50 + 100;  // repr_dim 39200, as in DrQ-v2
  const int64_t actor = trunk + (50 * 32 + 32) + (32 * 32 + 32) + (32 * 7 + 7);
  const int64_t head = (57 * 32 + 32) + (32 * 32 + 32) + 33 + 2 * (2 * 32);  // + the heads' LayerNorms
  EXPECT_EQ(agent.parameter_count(), encoder + actor + trunk + 2 * head);
  ReplayBuffer rb(spec, 7, 64);
  Rng rng(4);
  for (int e = 0; e < 2; ++e) {
    Observation o{{}, std::vector<uint8_t>(spec.frame_bytes())};
    for (auto& v : o.frame) v = static_cast<uint8_t>(rng());
    rb.AddFirst(o);
    for (int t = 1; t <= 5; ++t) {
      for (auto& v : o.frame) v = static_cast<uint8_t>(rng());
      rb.Add(std::vector<float>(7, 0.1f), 1.0f, false, t == 5, o);
    }
  }
  Batch b;
  rb.Sample(cfg.batch_size, 3, 0.99, 4, &rng, &b);
  ASSERT_EQ(b.obs_pixels.size(), 2u * 84 * 84 * 9);
  const Metrics m = agent.Update(b, 10);
  EXPECT_TRUE(std::isfinite(m.at("rl.critic_loss")));
  EXPECT_TRUE(std::isfinite(m.at("rl.actor_loss")));
  std::vector<uint8_t> px(84 * 84 * 9, 128);
  EXPECT_EQ(agent.Act(nullptr, px.data(), 0, true).size(), 7u);
}

// Trains `updates` steps on a fixed replay and returns the eval action on a probe state.
std::vector<float> TrainAndProbe(DrQV2* agent, ReplayBuffer* rb, uint64_t replay_seed, int updates) {
  Rng rng(replay_seed);
  Batch b;
  for (int i = 0; i < updates; ++i) {
    rb->Sample(16, 3, 0.99, 0, &rng, &b);
    agent->Update(b, 3000 + i);
  }
  std::vector<float> probe(6, 0.25f);
  auto a = agent->Act(probe.data(), nullptr, 0, true);
  auto noisy = agent->Act(probe.data(), nullptr, 5000, false);
  a.insert(a.end(), noisy.begin(), noisy.end());
  return a;
}

TEST(DrQV2, SameSeedSameUpdatesWithOneThread) {
  const ObsSpec spec{6, 0, 0, 0, 1};
  ReplayBuffer rb(spec, 3, 1000);
  FillStates(&rb, 5, 20, 6, 3);
  DrQV2 a(SmallConfig(), spec, 3, 42), b(SmallConfig(), spec, 3, 42), c(SmallConfig(), spec, 3, 43);
  const auto ra = TrainAndProbe(&a, &rb, 9, 25);
  const auto rb_ = TrainAndProbe(&b, &rb, 9, 25);
  const auto rc = TrainAndProbe(&c, &rb, 9, 25);
  EXPECT_EQ(ra, rb_);  // bit for bit
  EXPECT_NE(ra, rc);   // and the seed matters
}

TEST(DrQV2, CheckpointRoundTripGivesIdenticalActionsAndContinuesIdentically) {
  const ObsSpec spec{6, 0, 0, 0, 1};
  ReplayBuffer rb(spec, 3, 1000);
  FillStates(&rb, 5, 20, 6, 3);
  DrQV2 a(SmallConfig(), spec, 3, 7);
  TrainAndProbe(&a, &rb, 1, 10);
  const std::string path = (std::filesystem::temp_directory_path() / "psl_rl_agent_test.pt").string();
  a.Save(path);
  DrQV2 b(SmallConfig(), spec, 3, 999);  // other weights and RNG, replaced by Load
  b.Load(path);
  // Same optimizer moments and RNG state: further training stays bit-identical.
  EXPECT_EQ(TrainAndProbe(&a, &rb, 2, 10), TrainAndProbe(&b, &rb, 2, 10));
  DrQV2 other(SmallConfig(), ObsSpec{5, 0, 0, 0, 1}, 3, 1);
  EXPECT_THROW(other.Load(path), std::exception);
  std::filesystem::remove(path);
}

TEST(DrQV2, CudaRequestWithoutCudaFailsClearly) {
  if (DrQV2::CudaAvailable()) GTEST_SKIP() << "this libtorch has CUDA";
  DrQV2Config cfg = SmallConfig();
  cfg.device = Device::kCuda;
  EXPECT_THROW(DrQV2(cfg, ObsSpec{3, 0, 0, 0, 1}, 2, 1), std::runtime_error);
}

}  // namespace
}  // namespace methods::rl

#include "methods/rl/replay.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

namespace methods::rl {
namespace {

Observation StateObs(float v) { return {{v}, {}}; }
Observation FrameObs(const ObsSpec& s, uint8_t v) { return {{}, std::vector<uint8_t>(s.frame_bytes(), v)}; }

// Three episodes with state = global step index and reward r_g = g:
//   A: 0(first) 1 2 3 4(truncated)   B: 5(first) 6 7(terminated)   C: 8(first) 9 (still running)
void FillThreeEpisodes(ReplayBuffer* rb) {
  const std::vector<float> a = {0.5f};
  rb->AddFirst(StateObs(0));
  for (int g = 1; g <= 4; ++g) rb->Add(a, g, false, g == 4, StateObs(g));
  rb->AddFirst(StateObs(5));
  for (int g = 6; g <= 7; ++g) rb->Add(a, g, g == 7, false, StateObs(g));
  rb->AddFirst(StateObs(8));
  rb->Add(a, 9, false, false, StateObs(9));
}

TEST(ReplayBuffer, NStepReturnStopsAtEpisodeEndsAndKeepsTerminatedApartFromTruncated) {
  ObsSpec spec;
  spec.state_dim = 1;
  ReplayBuffer rb(spec, 1, 100);
  FillThreeEpisodes(&rb);
  EXPECT_EQ(rb.transitions(), 7);
  // obs state -> {R, D, next state} for n = 3, gamma = 0.5.
  const std::map<int, std::array<double, 3>> want = {
      {0, {1 + 0.5 * 2 + 0.25 * 3, 0.125, 3}},  // full window
      {1, {2 + 0.5 * 3 + 0.25 * 4, 0.125, 4}},  // window ends exactly at the truncation
      {2, {3 + 0.5 * 4, 0.25, 4}},              // truncated inside the window: bootstraps from step 4
      {3, {4, 0.5, 4}},
      {5, {6 + 0.5 * 7, 0.0, 7}},               // terminated: no bootstrap
      {6, {7, 0.0, 7}},
      {8, {9, 0.5, 9}},                         // newest stored step of a running episode
  };
  Rng rng(3);
  Batch b;
  std::set<int> seen;
  for (int round = 0; round < 20; ++round) {
    rb.Sample(32, 3, 0.5, 0, &rng, &b);
    for (int i = 0; i < b.size; ++i) {
      const int o = static_cast<int>(b.obs_state[i]);
      ASSERT_TRUE(want.count(o)) << "sampled a first step or a cross-episode window: obs " << o;
      EXPECT_NEAR(b.reward[i], want.at(o)[0], 1e-6) << "obs " << o;
      EXPECT_NEAR(b.discount[i], want.at(o)[1], 1e-6) << "obs " << o;
      EXPECT_EQ(b.next_state[i], want.at(o)[2]) << "obs " << o;
      EXPECT_EQ(b.action[i], 0.5f);
      seen.insert(o);
    }
  }
  EXPECT_EQ(seen.size(), want.size());
}

TEST(ReplayBuffer, FrameStacksAreRebuiltByIndexAndRepeatTheResetFrame) {
  ObsSpec spec{0, 2, 2, 3, 3};
  ReplayBuffer rb(spec, 1, 100);
  rb.AddFirst(FrameObs(spec, 10));
  for (int t = 1; t <= 5; ++t) rb.Add({0.f}, 0.f, false, t == 5, FrameObs(spec, static_cast<uint8_t>(10 + t)));
  std::vector<float> st;
  std::vector<uint8_t> px;
  rb.StackedObservation(0, &st, &px);  // reset: the first frame three times
  ASSERT_EQ(px.size(), 2u * 2 * 9);
  for (int p = 0; p < 4; ++p)
    for (int c = 0; c < 9; ++c) EXPECT_EQ(px[p * 9 + c], 10);
  rb.StackedObservation(4, &st, &px);  // frames 2, 3, 4 oldest first
  for (int p = 0; p < 4; ++p)
    for (int s = 0; s < 3; ++s)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(px[p * 9 + s * 3 + c], 12 + s);
  Rng rng(1);
  Batch b;
  rb.Sample(16, 1, 0.99, 0, &rng, &b);
  for (int i = 0; i < b.size; ++i) {
    const uint8_t newest = b.obs_pixels[i * 36 + 6];
    const uint8_t next_newest = b.next_pixels[i * 36 + 6];
    EXPECT_EQ(next_newest, newest + 1);  // n = 1: next obs is one step later
    EXPECT_EQ(b.obs_pixels[i * 36 + 3], std::max(10, newest - 1));
    EXPECT_EQ(b.obs_pixels[i * 36 + 0], std::max(10, newest - 2));
  }
}

TEST(ReplayBuffer, FifoEvictionKeepsOnlySampleableStacks) {
  ObsSpec spec{0, 1, 1, 3, 3};
  ReplayBuffer rb(spec, 1, 6);
  rb.AddFirst(FrameObs(spec, 0));
  for (int t = 1; t <= 20; ++t) rb.Add({0.f}, 1.f, false, false, FrameObs(spec, static_cast<uint8_t>(t)));
  EXPECT_EQ(rb.transitions(), 6);
  Rng rng(2);
  Batch b;
  rb.Sample(64, 1, 0.9, 0, &rng, &b);
  for (int i = 0; i < b.size; ++i) {
    // Steps 15..20 are stored; a stack needs its 3 frames stored, so the oldest obs is frame 17.
    EXPECT_GE(b.obs_pixels[i * 9 + 0], 15);
    EXPECT_GE(b.obs_pixels[i * 9 + 6], 17);
  }
}

TEST(ReplayBuffer, SaveLoadRoundTripSamplesIdentically) {
  ObsSpec spec;
  spec.state_dim = 1;
  ReplayBuffer a(spec, 1, 8), c(spec, 1, 8);
  FillThreeEpisodes(&a);
  const std::string path = (std::filesystem::temp_directory_path() / "psl_rl_replay_test.bin").string();
  a.Save(path);
  c.Load(path);
  EXPECT_EQ(c.transitions(), a.transitions());
  Rng r1(5), r2(5);
  Batch b1, b2;
  a.Sample(50, 3, 0.9, 0, &r1, &b1);
  c.Sample(50, 3, 0.9, 0, &r2, &b2);
  EXPECT_EQ(b1.obs_state, b2.obs_state);
  EXPECT_EQ(b1.reward, b2.reward);
  EXPECT_EQ(b1.discount, b2.discount);
  ReplayBuffer wrong(spec, 2, 8);
  EXPECT_THROW(wrong.Load(path), std::runtime_error);
  std::filesystem::remove(path);
}

TEST(ReplayBuffer, RejectsWrongShapesClearly) {
  ObsSpec spec;
  spec.state_dim = 2;
  ReplayBuffer rb(spec, 1, 10);
  EXPECT_THROW(rb.Add({0.f}, 0, false, false, StateObs(1)), std::logic_error);  // no AddFirst
  EXPECT_THROW(rb.AddFirst(StateObs(1)), std::invalid_argument);                 // 1 value, want 2
}

}  // namespace
}  // namespace methods::rl

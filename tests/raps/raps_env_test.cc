// The RAPS env wrapper on the real RS-Lift env (recorded step by step): one agent step = one primitive, reward
// summed and success OR-ed over its low-level steps, and the horizon counted in primitives.
#include <gtest/gtest.h>

#include "methods/raps/raps_env.h"
#include "methods/rl/env_obs.h"
#include "tests/raps/raps_test_util.h"

namespace methods::raps {
namespace {

using testing::ActionFor;
using testing::MakeCall;
using testing::RecordingEnv;

struct Wrapped {
  RecordingEnv* rec = nullptr;
  std::unique_ptr<RapsAgentEnv> env;
};
Wrapped Wrap(const std::string& task, RapsConfig config = {}) {
  auto rec = std::make_unique<RecordingEnv>(envs::MakeEnv(task));
  Wrapped w;
  w.rec = rec.get();
  RapsEnvOptions opt;
  opt.config = config;
  w.env = std::make_unique<RapsAgentEnv>(std::move(rec), opt);
  return w;
}

TEST(RapsEnv, OneAgentStepRunsOnePrimitiveAndSumsItsRewards) {
  Wrapped w = Wrap("RS-Lift");
  w.env->Reset(1);
  const rl::AgentStep s = w.env->Step(ActionFor(MakeCall("drop", {0.1})));
  ASSERT_GT(w.rec->steps_.size(), 1u);
  double sum = 0;
  for (const envs::StepResult& r : w.rec->steps_) sum += r.reward;
  EXPECT_EQ(s.env_steps, static_cast<int>(w.rec->steps_.size()));
  EXPECT_NEAR(s.reward, sum, 1e-9);
  EXPECT_GT(s.reward, w.rec->steps_.back().reward) << "the sum, not the last step's reward";
  EXPECT_FALSE(s.success);
  EXPECT_EQ(static_cast<int>(s.obs.state.size()), w.env->spec().state_dim);
}

// The calls that grasp RS-Lift's cube from the current pose (above it, open, top_grasp to its centre).
std::vector<testing::Call> GraspCalls(const Eigen::Vector3d& ee, const Eigen::Vector3d& cube) {
  const double hover = 0.08;
  return {MakeCall("move_delta_ee_pose", {cube.x() - ee.x(), cube.y() - ee.y(), cube.z() + hover - ee.z()}),
          MakeCall("open_gripper", {}), MakeCall("top_grasp", {hover})};
}

// Grasp and lift the cube, then drop it back with the hand: success holds during the drop's first low-level steps
// and not at its end, so the drop reports success (OR over its steps) while the env's final test fails.
TEST(RapsEnv, SuccessIsOredOverTheLowLevelSteps) {
  for (RapsReward mode : {RapsReward::kSum, RapsReward::kSuccess}) {
    RapsConfig cfg;
    cfg.reward = mode;
    Wrapped w = Wrap("RS-Lift", cfg);
    w.env->Reset(2);
    const Eigen::Vector3d cube = w.env->env().GetState().objects[0].pos_w;
    for (const testing::Call& c : GraspCalls(w.env->last_obs().ee_pos_w, cube)) EXPECT_FALSE(w.env->Step(ActionFor(c)).success);
    const rl::AgentStep lift = w.env->Step(ActionFor(MakeCall("lift", {0.1})));
    EXPECT_TRUE(lift.success);
    EXPECT_TRUE(w.env->env().Success());
    w.rec->steps_.clear();
    const rl::AgentStep drop = w.env->Step(ActionFor(MakeCall("drop", {0.2})));
    EXPECT_FALSE(w.env->env().Success()) << "the cube should be back on the table";
    EXPECT_TRUE(w.rec->steps_.front().success);
    EXPECT_TRUE(drop.success);
    if (mode == RapsReward::kSuccess) {
      EXPECT_EQ(lift.reward, 1.0);
      EXPECT_EQ(drop.reward, 1.0);
    } else {
      double sum = 0;
      for (const envs::StepResult& r : w.rec->steps_) sum += r.reward;
      EXPECT_NEAR(drop.reward, sum, 1e-9);
    }
    EXPECT_TRUE(drop.truncated) << "RS-Lift is one stage: 5 primitives";
  }
}

TEST(RapsEnv, HorizonCountsPrimitives) {
  EXPECT_EQ(HorizonFor(envs::MakeEnv("RS-Lift")->task(), 0), 5);
  EXPECT_EQ(HorizonFor(envs::MakeEnv("RS-Can")->task(), 0), 15);
  EXPECT_EQ(HorizonFor(envs::MakeEnv("RS-Can")->task(), 7), 7);
  RapsConfig cfg;
  cfg.horizon = 3;
  Wrapped w = Wrap("RS-Lift", cfg);
  EXPECT_EQ(w.env->episode_agent_steps(), 3);
  for (int episode = 0; episode < 2; ++episode) {
    w.env->Reset(episode);
    for (int k = 1; k <= 3; ++k) {
      const rl::AgentStep s = w.env->Step(ActionFor(MakeCall(k % 2 ? "lift" : "drop", {0.02})));
      EXPECT_EQ(s.truncated, k == 3) << "primitive " << k;
      EXPECT_FALSE(s.terminated);
    }
    const std::map<std::string, double> m = w.env->EpisodeMetrics();
    EXPECT_NEAR(m.at("raps.share.lift"), 2.0 / 3, 1e-9);
    EXPECT_NEAR(m.at("raps.share.drop"), 1.0 / 3, 1e-9);
  }
}

TEST(RapsEnv, FixedCameraIsRenderedOncePerPrimitive) {
  RapsConfig cfg;
  cfg.obs = RapsObs::kFixed;
  Wrapped w = Wrap("RS-Lift", cfg);
  EXPECT_TRUE(w.env->spec().pixels());
  const rl::Observation o = w.env->Reset(0);
  EXPECT_EQ(static_cast<int64_t>(o.frame.size()), w.env->spec().frame_bytes());
  const rl::AgentStep s = w.env->Step(ActionFor(MakeCall("lift", {0.05})));
  EXPECT_EQ(static_cast<int64_t>(s.obs.frame.size()), w.env->spec().frame_bytes());
  EXPECT_TRUE(w.rec->steps_.back().obs.frames.empty()) << "no camera on the low-level steps";
}

TEST(RapsEnv, PrimitiveListMustFitTheLibrary) {
  RapsConfig cfg;
  cfg.primitives = "lift,pull_lever";
  EXPECT_THROW(Wrap("RS-Lift", cfg), std::invalid_argument);
  const Selection s = SelectPrimitives("K-Microwave", "kitchen", "all");
  EXPECT_EQ(s.key, "task");
  EXPECT_NE(s.error.find("no kitchen primitive library"), std::string::npos);
}

}  // namespace
}  // namespace methods::raps

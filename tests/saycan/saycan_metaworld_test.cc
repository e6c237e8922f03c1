// saycan on the Meta-World Sawyer: the recorded App. E.4 answers ground to the App. G stages, and whole episodes
// (Sequencer with oracle poses and MuJoCo collisions, mocap primitives) solve MW-BinPick and MW-Assembly.
#include <gtest/gtest.h>

#include "envs/registry.h"
#include "methods/method.h"
#include "methods/saycan/saycan_plan.h"
#include "methods/saycan/saycan_skills.h"

namespace methods::saycan {
namespace {

harness::ParamSet Defaults() {
  harness::ParamSet params;
  for (const auto& p : FindMethod("saycan")->params) params.Set(p.name, p.default_value);
  return params;
}

seq::SeqConfig Config() {
  seq::SeqConfig c = seq::SeqParamTable().Read(Defaults());  // saycan's defaults: oracle poses, planned moves
  c.collision = seq::Collision::kSim;
  c.stage_timeout = 1 << 30;  // as SayCanMethod: the primitives end their own stages
  return c;
}

TEST(SayCanMetaWorld, RecordedAnswersGroundToTheAppGStages) {
  for (const char* name : {"MW-BinPick", "MW-Assembly", "MW-Hammer"}) {
    SCOPED_TRACE(name);
    const std::unique_ptr<envs::Env> env = envs::MakeEnv(name);
    const SayCanPlan plan = MakeSayCanPlan(env->task(), Defaults());
    ASSERT_TRUE(plan) << plan.error;
    const std::vector<seq::SeqStep> app_g = seq::GroundPlanExact(env->task());
    ASSERT_EQ(plan.steps.size(), app_g.size());
    for (size_t k = 0; k < app_g.size(); ++k) {
      EXPECT_EQ(plan.steps[k].condition, app_g[k].condition) << k;
      EXPECT_EQ(plan.steps[k].object, app_g[k].object) << k;
      EXPECT_EQ(plan.steps[k].region, app_g[k].region) << k;
    }
  }
}

// "lift wrench" has no primitive (the pick already lifts; a lift is no Sequencer stage): a grounding failure.
TEST(SayCanMetaWorld, DisassemblesLiftSkillFailsAsGrounding) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv("MW-Disassemble");
  const SayCanPlan plan = MakeSayCanPlan(env->task(), Defaults());
  EXPECT_EQ(plan.failure, PlanFailure::kGrounding);
  EXPECT_NE(plan.error.find("lift wrench"), std::string::npos) << plan.error;
}

class SayCanMetaWorldEpisodes : public ::testing::TestWithParam<std::string> {};

TEST_P(SayCanMetaWorldEpisodes, SolveFiveOfFiveSeeds) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv(GetParam());
  const SayCanPlan plan = MakeSayCanPlan(env->task(), Defaults());
  ASSERT_TRUE(plan) << plan.error;
  seq::Sequencer seq(env.get(), plan.steps, Config());
  int solved = 0;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const SayCanEpisode ep = RunSayCanEpisode(seq, seed, SkillConfig{});
    EXPECT_TRUE(ep.outcome.success) << "seed " << seed << ": " << ep.failure;
    solved += ep.outcome.success;
  }
  EXPECT_EQ(solved, 5);
}

INSTANTIATE_TEST_SUITE_P(Tasks, SayCanMetaWorldEpisodes, ::testing::Values("MW-BinPick", "MW-Assembly", "MW-Hammer"),
                         [](const auto& info) {
                           std::string name = info.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

}  // namespace
}  // namespace methods::saycan

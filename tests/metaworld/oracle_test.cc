// The Meta-World scripts solve a few eval episodes of every MW task at PSL's horizon through ordinary env Steps
// (the objects are held by the pads' friction; the only weld is the Sawyer's hand to its mocap).
#include <gtest/gtest.h>

#include <algorithm>

#include "envs/metaworld/metaworld_tasks.h"
#include "envs/registry.h"
#include "methods/evaluation.h"
#include "methods/scripted/scripted_method.h"

namespace methods::scripted {
namespace {

class MetaWorldOracle : public ::testing::TestWithParam<std::string> {};

TEST_P(MetaWorldOracle, SolvesThreeEvalEpisodesWithinTheHorizon) {
  auto env = envs::MakeEnv(GetParam());
  for (int i = 0; i < 3; ++i) {
    const ScriptedOutcome r = RunScriptedEpisode(*env, EvalEpisodeSeed(0, i), 1.0);
    EXPECT_TRUE(r.success_at_task_horizon) << GetParam() << " episode " << i;
    EXPECT_EQ(r.outcome.stages_completed, static_cast<int>(env->task().plan.size())) << GetParam();
    EXPECT_LE(r.outcome.length, env->task().horizon);
  }
}

INSTANTIATE_TEST_SUITE_P(AllTasks, MetaWorldOracle, ::testing::ValuesIn(envs::metaworld::MetaWorldTaskNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

}  // namespace
}  // namespace methods::scripted

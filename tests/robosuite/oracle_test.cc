// The scripted oracle solves a few episodes of a few tasks through ordinary env Steps, holding objects by
// friction through the finger pads (the model has no weld or other equality constraint to cheat with).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "envs/registry.h"
#include "methods/scripted/oracle_policy.h"
#include "methods/scripted/pick_place_script.h"
#include "methods/scripted/scripted_method.h"

namespace methods::scripted {
namespace {

struct OracleCase {
  const char* task;
  double horizon_scale;
};

class OracleTest : public ::testing::TestWithParam<OracleCase> {};

TEST_P(OracleTest, SolvesTwoSeeds) {
  auto env = envs::MakeEnv(GetParam().task);
  for (uint64_t seed : {0, 1}) {
    const ScriptedOutcome r = RunScriptedEpisode(*env, seed, GetParam().horizon_scale);
    EXPECT_TRUE(r.outcome.success) << GetParam().task << " seed " << seed;
    EXPECT_EQ(r.outcome.stages_completed, static_cast<int>(env->task().plan.size())) << GetParam().task;
  }
}

INSTANTIATE_TEST_SUITE_P(FewTasks, OracleTest,
                         ::testing::Values(OracleCase{"RS-Lift", 2}, OracleCase{"RS-Door", 4},
                                           OracleCase{"RS-Bread", 4}, OracleCase{"RS-NutRound", 4}),
                         [](const auto& info) {
                           std::string name = info.param.task;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

TEST(OraclePhysics, LiftedCubeIsHeldByBothPadsWithoutWelds) {
  auto env = envs::MakeEnv("RS-Lift");
  EXPECT_EQ(env->model()->neq, 0) << "no equality constraints (welds) in the model";
  envs::Obs obs = env->Reset(3);
  auto policy = MakeOraclePolicy(*env, obs);
  bool lifted_while_grasped = false;
  for (int t = 0; t < 50; ++t) {
    const envs::StepResult r = env->Step(policy->Act(*env, obs));
    obs = r.obs;
    if (r.success) {
      EXPECT_TRUE(env->IsGrasped(0)) << "lifted cube not touching both pads at step " << t;
      lifted_while_grasped = true;
    }
  }
  EXPECT_TRUE(lifted_while_grasped);
  EXPECT_GT(obs.gripper_opening, 0.03) << "fingers rest on the cube faces";
}

TEST(OracleScripts, UnknownObjectHasNoGraspSpec) {
  auto env = envs::MakeEnv("RS-Lift");
  envs::Obs obs = env->Reset(0);
  EXPECT_NO_THROW(MakeOraclePolicy(*env, obs));
  EXPECT_THROW(GraspSpecFor("teapot"), std::invalid_argument);
}

}  // namespace
}  // namespace methods::scripted

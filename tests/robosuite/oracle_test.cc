// The scripted oracle solves a few episodes of a few tasks through ordinary env Steps, holding objects by
// friction through the finger pads (the model has no weld or other equality constraint to cheat with).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "envs/registry.h"
#include "methods/evaluation.h"
#include "methods/scripted/oracle_policy.h"
#include "methods/scripted/pick_place_script.h"
#include "methods/scripted/scripted_method.h"
#include "tests/harness/param_table_checks.h"

namespace methods::scripted {
namespace {

TEST(ScriptedParams, EveryFieldIsDeclaredOnce) {
  test_params::ExpectDeclaredOnce(ScriptedParamTable(), ScriptedMethod().params);
}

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

// Episodes of the oracle grid (experiments/oracle.yaml: cell seed 0, horizon x4) that failed before the fixes
// described in methods/scripted/README.md, each checked for the failure it had.
struct EvalRun {
  bool success = false;
  int stages = 0;
  double max_wrist = 0;  // largest |joint 7| over the episode, rad
  double max_elbow = -10;  // largest joint 4 over the episode (straight elbow near -0.47, limit -0.0698), rad
};
EvalRun RunEvalEpisode(envs::Env& env, int64_t i, double scale) {
  envs::Obs obs = env.Reset(EvalEpisodeSeed(0, i));
  auto policy = MakeOraclePolicy(env, obs);
  EvalRun run;
  const int steps = static_cast<int>(std::ceil(env.task().horizon * scale));
  for (int t = 0; t < steps; ++t) {
    const envs::StepResult r = env.Step(policy->Act(env, obs));
    obs = r.obs;
    run.success = run.success || r.success;
    run.max_wrist = std::max(run.max_wrist, std::abs(obs.joint_pos[6]));
    run.max_elbow = std::max(run.max_elbow, obs.joint_pos[3]);
  }
  run.stages = policy->stages_completed();
  return run;
}

TEST(OracleFixes, CarriedCerealClearsTheStandingMilk) {
  // Eval episodes 7 and 12: the cereal box, carried at its fixed height over the standing milk, knocked it over.
  auto env = envs::MakeEnv("RS-CerealMilk");
  for (int64_t i : {7, 12}) {
    const EvalRun run = RunEvalEpisode(*env, i, 4);
    EXPECT_TRUE(run.success) << "eval episode " << i;
    const Eigen::Matrix3d milk = env->GetState().objects[0].quat_w.toRotationMatrix();
    EXPECT_GT(milk(2, 2), 0.95) << "milk knocked over in eval episode " << i;
  }
}

TEST(OracleFixes, TurnedSquareNutKeepsTheWristInsideItsRange) {
  // Eval episode 5: turning the square nut's handle toward the base ran joint 7 into its limit (2.8973 rad).
  auto env = envs::MakeEnv("RS-NutSquare");
  const EvalRun run = RunEvalEpisode(*env, 5, 4);
  EXPECT_TRUE(run.success);
  EXPECT_LT(run.max_wrist, 2.8973 - 0.05);
}

TEST(OracleFixes, NutAssemblyReachesTheSecondNutAfterTheFarPeg) {
  // Eval episode 0: after the round nut's release the arm was at full stretch (elbow at its limit) and the
  // OSC stalled on the way to the square nut, whose grasp turn (the shortest way round) then ran joint 7
  // into its limit. Eval episodes 3 and 13: the hand, turned half round with the reset lean, leaned toward the
  // base over the far peg; the elbow went past straight to its limit and the OSC stalled there for good.
  // With the lean kept away from the base the elbow stays well bent.
  auto env = envs::MakeEnv("RS-NutAssembly");
  for (int64_t i : {0, 3, 13}) {
    const EvalRun run = RunEvalEpisode(*env, i, 4);
    EXPECT_TRUE(run.success) << "eval episode " << i;
    EXPECT_EQ(run.stages, 4) << "eval episode " << i;
    EXPECT_LT(run.max_elbow, -0.8) << "elbow near or past straight in eval episode " << i;
  }
}

TEST(OracleScripts, UnknownObjectHasNoGraspSpec) {
  auto env = envs::MakeEnv("RS-Lift");
  envs::Obs obs = env->Reset(0);
  EXPECT_NO_THROW(MakeOraclePolicy(*env, obs));
  EXPECT_THROW(manipulation::GraspSpecFor("teapot"), std::invalid_argument);
}

}  // namespace
}  // namespace methods::scripted

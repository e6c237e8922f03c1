// psl.obs state_local+object (methods/psl/learn_env.h): state_local with the stage object's position in the
// end-effector frame, where the object is the one the stage grasps and, in a place stage, the one the hand took.
#include <gtest/gtest.h>

#include "envs/registry.h"
#include "methods/psl/learn_env.h"
#include "methods/seq/config.h"

namespace methods::psl {
namespace {

TEST(PslLocalObjectState, IsStateLocalWithTheObjectInTheHandFrameAfterTheTarget) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnvFactory("RS-CanBread")();
  envs::Obs obs = env->Reset(4);
  for (int t = 0; t < 5; ++t) obs = env->Step(Eigen::VectorXd::Constant(env->task().action_dim, 0.3)).obs;
  seq::TargetPose target;
  target.pos_w = Eigen::Vector3d(0.1, -0.2, 1.0);
  target.quat_w = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d can = env->GetState().objects.at(0).pos_w;
  const std::vector<float> local = LocalState(target, obs), with = LocalObjectState(target, can, obs);
  ASSERT_EQ(static_cast<int>(with.size()), kStateLocalObjectDim);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(with[i], local[i]) << i;
  for (int i = 7; i < kStateLocalDim; ++i) EXPECT_EQ(with[i + 3], local[i]) << i;
  // Back to the world frame through the hand's pose.
  const Eigen::Vector3d rel(with[7], with[8], with[9]);
  EXPECT_LT((obs.ee_quat_w.normalized() * rel + obs.ee_pos_w - can).norm(), 1e-5);
  const std::vector<float> none = LocalObjectState(target, std::nullopt, obs);
  for (int i = 7; i < 10; ++i) EXPECT_EQ(none[i], 0.f) << i;
}

TEST(PslLocalObjectState, APlaceStageShowsTheObjectTheGraspTookNotTheRegion) {
  envs::EnvFactory factory = envs::MakeEnvFactory("RS-CanBread");
  std::unique_ptr<envs::Env> env = factory();
  const std::vector<seq::SeqStep> plan = seq::GroundPlanExact(env->task());
  ASSERT_EQ(plan[1].condition, seq::Condition::kPlace);
  seq::SeqConfig config;
  config.motion_plan = false;
  config.stage_timeout = 2;  // the grasp stage times out after 2 steps: the next one is the place
  PslEnvOptions options;
  options.psl.obs = PslObs::kStateLocalObject;
  PslAgentEnv agent(std::move(env), plan, config, options);
  ASSERT_EQ(agent.spec().state_dim, kStateLocalObjectDim);
  EXPECT_EQ(static_cast<int>(agent.Reset(1).state.size()), kStateLocalObjectDim);
  EXPECT_EQ(agent.sequencer().stage_object(), plan[0].object);
  const std::vector<float> still(agent.action_dim(), 0.f);
  while (agent.sequencer().stage() == 0) agent.Step(still);
  ASSERT_EQ(agent.sequencer().stage(), 1);
  EXPECT_EQ(agent.sequencer().stage_object(), plan[0].object);  // the can, which the hand went for
  EXPECT_NE(plan[1].object, plan[0].object);
}

}  // namespace
}  // namespace methods::psl

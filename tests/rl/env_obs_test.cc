// Observation builders of methods/rl/env_obs.h on a real task: state_global+local is state_global followed by each
// object's pose in the end-effector site frame (the state analog of adding the wrist camera, Fig. C.5), and an
// e2e cell and a raps cell train with it.
#include <gtest/gtest.h>

#include "envs/registry.h"
#include "methods/rl/env_obs.h"
#include "tests/rl/learner_helpers.h"

namespace methods::rl {
namespace {

using namespace methods::rl::testing;

TEST(EnvObs, GlobalLocalStateIsTheGlobalStateThenEachObjectInTheHandFrame) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnvFactory("RS-CanBread")();
  envs::Obs obs = env->Reset(5);
  for (int t = 0; t < 5; ++t) obs = env->Step(Eigen::VectorXd::Constant(env->task().action_dim, 0.3)).obs;
  const envs::State state = env->GetState();
  const std::vector<float> global = GlobalState(state, obs), both = GlobalLocalState(state, obs);
  ASSERT_EQ(static_cast<int>(both.size()), GlobalLocalStateDim(env->task(), state));
  ASSERT_EQ(both.size(), global.size() + 7 * state.objects.size());
  for (size_t i = 0; i < global.size(); ++i) EXPECT_EQ(both[i], global[i]) << i;
  const Eigen::Quaterniond q_ee = obs.ee_quat_w.normalized();
  for (size_t k = 0; k < state.objects.size(); ++k) {
    const float* local = &both[global.size() + 7 * k];
    // Back to the world frame: the hand's pose composed with the object's pose in the hand frame.
    const Eigen::Vector3d p_rel(local[0], local[1], local[2]);
    const Eigen::Quaterniond q_rel(local[3], local[4], local[5], local[6]);
    EXPECT_LT((q_ee * p_rel + obs.ee_pos_w - state.objects[k].pos_w).norm(), 1e-5) << k;
    EXPECT_GT(std::abs((q_ee * q_rel).dot(state.objects[k].quat_w.normalized())), 1 - 1e-5) << k;
    EXPECT_GE(local[3], 0.f);  // w >= 0, like every quaternion the learners see
  }
}

TEST(EnvObs, E2EAndRapsTrainWithTheLocalViewAdded) {
  for (const std::string method : {"e2e", "raps"}) {
    const CellContext ctx = TinyCell(method, "RS-Lift", 2, {{method + ".obs", std::string("state_global+local")}});
    MemoryRecorder rec(ScratchDir(method + "_local"));
    FindMethod(method)->make()->Run(ctx, rec);
    EXPECT_EQ(rec.curve.size(), 2u) << method;  // episodes 0 and 2
    EXPECT_EQ(rec.Phase("train").size(), 2u) << method;
  }
}

}  // namespace
}  // namespace methods::rl

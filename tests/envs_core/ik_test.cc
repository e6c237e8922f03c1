// IK: reachable targets (from forward kinematics of random in-limit configurations) are reached; targets
// out of the arm's reach are reported as not converged with an honest residual.
#include "envs/core/ik.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "envs/core/mujoco_env.h"
#include "envs/core/table_cube_task.h"

namespace envs {
namespace {

class IkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    env_ = MakeMujocoEnv(MakeTableCubeTask());
    env_->Reset(0);
    solver_ = std::make_unique<IkSolver>(*env_);
  }
  // A random configuration near q0 (a realistic, collision-free workspace pose).
  Eigen::VectorXd RandomNearHome(Rng* rng, double spread) {
    Eigen::VectorXd q = env_->Reset(0).joint_pos;
    std::uniform_real_distribution<double> u(-spread, spread);
    for (int i = 0; i < 7; ++i) q[i] += u(*rng);
    q[3] = std::min(q[3], -0.2);
    return q;
  }
  std::unique_ptr<Env> env_;
  std::unique_ptr<IkSolver> solver_;
};

TEST_F(IkTest, ReachesPositionTargetsFromForwardKinematics) {
  Rng rng(1);
  const Eigen::VectorXd home = env_->Reset(0).joint_pos;
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q_goal = RandomNearHome(&rng, 0.5);
    const Eigen::Isometry3d goal = solver_->SitePose(q_goal, env_->data());
    const IkResult r = solver_->Solve({goal.translation(), std::nullopt}, home, env_->data(), &rng);
    ASSERT_EQ(r.status, IkStatus::kSuccess) << "target " << k << " residual " << r.pos_error;
    EXPECT_LT((solver_->SitePose(r.q, env_->data()).translation() - goal.translation()).norm(), 1e-3);
  }
}

TEST_F(IkTest, ReachesPoseTargetsWithOrientation) {
  Rng rng(2);
  const Eigen::VectorXd home = env_->Reset(0).joint_pos;
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q_goal = RandomNearHome(&rng, 0.4);
    const Eigen::Isometry3d goal = solver_->SitePose(q_goal, env_->data());
    const IkResult r = solver_->Solve({goal.translation(), Eigen::Quaterniond(goal.linear())}, home, env_->data(), &rng);
    ASSERT_TRUE(r) << "target " << k << " pos " << r.pos_error << " rot " << r.rot_error;
    const Eigen::Isometry3d got = solver_->SitePose(r.q, env_->data());
    EXPECT_LT(Eigen::AngleAxisd(got.linear() * goal.linear().transpose()).angle(), 0.01);
    for (int i = 0; i < 7; ++i) {
      const int joint = env_->model()->dof_jntid[env_->arm_dof_adr()[i]];
      EXPECT_GE(r.q[i], env_->model()->jnt_range[2 * joint] - 1e-12);
      EXPECT_LE(r.q[i], env_->model()->jnt_range[2 * joint + 1] + 1e-12);
    }
  }
}

TEST_F(IkTest, ReportsUnreachableTargetsAsNotConverged) {
  Rng rng(3);
  const Eigen::VectorXd home = env_->Reset(0).joint_pos;
  const Eigen::Vector3d base(-0.56, 0.0, 0.912);
  const IkResult far = solver_->Solve({base + Eigen::Vector3d(2.0, 0, 0), std::nullopt}, home, env_->data(), &rng);
  EXPECT_EQ(far.status, IkStatus::kNotConverged);
  EXPECT_STREQ(AsString(far.status), "not_converged");
  EXPECT_GT(far.pos_error, 0.8);  // the arm reaches about 0.86 m from the shoulder
  EXPECT_EQ(far.attempts, IkOptions{}.restarts + 1);
  EXPECT_FALSE(far);
}

TEST_F(IkTest, SameRngSameAnswer) {
  const Eigen::VectorXd home = env_->Reset(0).joint_pos;
  const IkTarget target{Eigen::Vector3d(0.1, 0.2, 0.95), Eigen::Quaterniond(0, 1, 0, 0)};
  Rng a(5), b(5);
  EXPECT_EQ(solver_->Solve(target, home, env_->data(), &a).q, solver_->Solve(target, home, env_->data(), &b).q);
}

TEST_F(IkTest, RejectsBadSeedAndTarget) {
  Rng rng(0);
  EXPECT_THROW(solver_->Solve({}, Eigen::VectorXd::Zero(3), env_->data(), &rng), std::invalid_argument);
  IkTarget nan_target;
  nan_target.pos_w.x() = std::nan("");
  EXPECT_THROW(solver_->Solve(nan_target, Eigen::VectorXd::Zero(7), env_->data(), &rng), std::invalid_argument);
}

}  // namespace
}  // namespace envs

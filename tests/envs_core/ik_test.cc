// IK: reachable targets (from forward kinematics of random in-limit configurations) are reached; targets
// out of the arm's reach are reported as not converged with an honest residual; the accept callback, the
// position-only fallback and both restart distributions. (Both robots: robots_test.cc.)
#include "envs/core/ik.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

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

TEST_F(IkTest, RejectedSolutionsMoveOnToTheNextRestart) {
  const Eigen::VectorXd home = env_->Reset(0).joint_pos;
  const Eigen::Isometry3d goal = solver_->SitePose(home, env_->data());
  const IkTarget target{goal.translation() + Eigen::Vector3d(0.05, 0, -0.05), Eigen::Quaterniond(goal.linear())};
  // The seed's converged solution is turned down; the next converged one is taken.
  int calls = 0;
  const IkAccept second = [&](const Eigen::VectorXd&) { return ++calls >= 2; };
  Rng rng(8);
  const IkResult r = solver_->Solve(target, home, env_->data(), &rng, IkOptions{}, second);
  ASSERT_EQ(r.status, IkStatus::kSuccess);
  EXPECT_EQ(calls, 2);
  EXPECT_GE(r.attempts, 2);
  Rng again(8);
  const IkResult none =
      solver_->Solve(target, home, env_->data(), &again, IkOptions{}, [](const Eigen::VectorXd&) { return false; });
  EXPECT_EQ(none.status, IkStatus::kRejected);
  EXPECT_STREQ(AsString(none.status), "rejected");
  EXPECT_EQ(none.attempts, IkOptions{}.restarts + 1);
  EXPECT_FALSE(none);
}

TEST_F(IkTest, PositionOnlyFallbackForAnOrientationOutOfReach) {
  const Eigen::VectorXd home = env_->Reset(0).joint_pos;
  // The fingers pointing back at the robot 0.66 m in front of its shoulder: the hand would have to be 0.9 m out,
  // beyond the arm's reach (about 0.81 m to link7), while the point itself is easy to reach from above.
  const Eigen::Quaterniond back(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()));  // site z -> world -x
  const IkTarget target{Eigen::Vector3d(0.1, 0.0, 1.0), back};
  IkOptions options;
  options.restarts = 4;
  Rng a(2), b(2);
  const IkResult strict = solver_->Solve(target, home, env_->data(), &a, options);
  EXPECT_EQ(strict.status, IkStatus::kNotConverged);
  EXPECT_EQ(strict.attempts, 5);
  options.position_fallback = true;
  const IkResult loose = solver_->Solve(target, home, env_->data(), &b, options);
  ASSERT_EQ(loose.status, IkStatus::kPositionOnly);
  EXPECT_STREQ(AsString(loose.status), "position_only");
  EXPECT_TRUE(loose);
  EXPECT_GT(loose.attempts, 5);  // the full pose from every start first
  EXPECT_LT(loose.pos_error, options.pos_tolerance);
  EXPECT_GT(loose.rot_error, options.rot_tolerance);
  EXPECT_LT((solver_->SitePose(loose.q, env_->data()).translation() - target.pos_w).norm(), options.pos_tolerance);
}

TEST_F(IkTest, GaussianRestartsStayNearTheSeedAndFollowTheRng) {
  const Eigen::VectorXd home = env_->Reset(0).joint_pos;
  IkOptions options;
  options.restart = IkRestart::kGaussian;
  options.restart_sigma = 0.3;
  options.max_iterations = 0;  // no descent: q is the start itself
  options.restarts = 3;
  const IkTarget far{Eigen::Vector3d(3, 0, 1), std::nullopt};
  Rng a(11), b(11);
  const IkResult ra = solver_->Solve(far, home, env_->data(), &a, options);
  EXPECT_EQ(ra.attempts, 4);
  EXPECT_EQ(ra.iterations, 0);
  EXPECT_EQ(ra.q, solver_->Solve(far, home, env_->data(), &b, options).q);
  Rng fresh(11);
  EXPECT_NE(a(), fresh());  // the restarts were drawn from the caller's generator
  EXPECT_LT((ra.q - home).cwiseAbs().maxCoeff(), 6 * options.restart_sigma);
}

TEST_F(IkTest, RejectsBadOptions) {
  Rng rng(0);
  const Eigen::VectorXd home = env_->Reset(0).joint_pos;
  IkOptions bad;
  bad.pos_tolerance = 0;
  EXPECT_THROW(solver_->Solve({Eigen::Vector3d(0, 0, 1), std::nullopt}, home, env_->data(), &rng, bad),
               std::invalid_argument);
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

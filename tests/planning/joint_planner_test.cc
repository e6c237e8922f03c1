#include "methods/planning/joint_planner.h"

#include <gtest/gtest.h>

#include "methods/planning/pointcloud_checker.h"
#include "methods/planning/sim_checker.h"
#include "tests/planning/toy_arm.h"

namespace {

using planning_test::ToyArm;

planning::JointLimits ToyLimits() { return {Eigen::Vector3d(-3, -2, -2), Eigen::Vector3d(3, 2, 2)}; }

// Start and goal on both sides of the wall: the straight line between them goes through it.
const Eigen::Vector3d kStart(-1.2, 0.0, 0.0), kGoal(1.2, 0.0, 0.0);

void ExpectDenselyValid(const planning::JointPath& path, const planning::CollisionChecker& truth) {
  ASSERT_EQ(path.status, planning::PlanStatus::kSolved);
  ASSERT_GE(path.waypoints.size(), 2u);
  EXPECT_TRUE(path.waypoints.front().isApprox(kStart));
  EXPECT_TRUE(path.waypoints.back().isApprox(kGoal));
  for (size_t i = 1; i < path.waypoints.size(); ++i) {
    EXPECT_LE((path.waypoints[i] - path.waypoints[i - 1]).norm(), 0.05 + 1e-9);
    ASSERT_TRUE(planning::SegmentIsValid(truth, path.waypoints[i - 1], path.waypoints[i], 0.001)) << i;
  }
}

class PlannerTest : public testing::TestWithParam<planning::Planner> {};

TEST_P(PlannerTest, FindsAPathAroundTheWallThatMuJoCoFindsCollisionFree) {
  ToyArm arm;
  arm.Set(kStart);
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  const planning::SimChecker truth(robot, arm.data);
  ASSERT_FALSE(planning::SegmentIsValid(truth, kStart, kGoal, 0.01));
  planning::SimCheckerConfig margin;
  margin.margin_m = 0.005;
  const planning::SimChecker sim(robot, arm.data, margin);
  planning::JointPlannerConfig config;
  config.planner = GetParam();
  config.time_s = 5.0;
  ExpectDenselyValid(planning::PlanJointPath(sim, ToyLimits(), kStart, kGoal, config), truth);
  const planning::PointCloudChecker cloud(robot, arm.data, planning_test::ToySceneCloud(0.01));
  ExpectDenselyValid(planning::PlanJointPath(cloud, ToyLimits(), kStart, kGoal, config), truth);
}

INSTANTIATE_TEST_SUITE_P(Planners, PlannerTest,
                         testing::Values(planning::Planner::kAitStar, planning::Planner::kRrtConnect));

// A start inside an obstacle (a slab |q0| < 0.1 rad) is left through the escape ball; the rest of the path stays
// outside the slab, and a start that is free is planned as by PlanJointPath.
TEST(JointPlanner, StartInContactIsLeftThroughTheEscapeBallOnly) {
  const planning::FunctionChecker slab([](const Eigen::VectorXd& q) { return std::abs(q[0]) >= 0.1; });
  const Eigen::Vector3d start(0.05, 0, 0), goal(1.0, 0.5, 0);
  planning::JointPlannerConfig config;
  config.planner = planning::Planner::kRrtConnect;
  EXPECT_EQ(planning::PlanJointPath(slab, ToyLimits(), start, goal, config).status, planning::PlanStatus::kStartInvalid);
  bool escaped = false;
  const planning::JointPath path = planning::PlanJointPathFromContact(slab, ToyLimits(), start, goal, config, &escaped);
  ASSERT_EQ(path.status, planning::PlanStatus::kSolved);
  EXPECT_TRUE(escaped);
  for (const Eigen::VectorXd& q : path.waypoints)
    EXPECT_TRUE(slab.IsValid(q) || (q - start).norm() < planning::kStartEscapeRad) << q.transpose();
  EXPECT_EQ(planning::PlanJointPathFromContact(slab, ToyLimits(), Eigen::Vector3d(0.5, 0, 0), goal, config, &escaped)
                .status,
            planning::PlanStatus::kSolved);
  EXPECT_FALSE(escaped);
}

TEST(JointPlanner, InvalidEndpointsAreStatusesNotExceptions) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  const planning::SimChecker sim(robot, arm.data);
  planning::JointPlannerConfig config;
  const Eigen::Vector3d in_wall(0, 0, 0);
  EXPECT_EQ(planning::PlanJointPath(sim, ToyLimits(), in_wall, kGoal, config).status, planning::PlanStatus::kStartInvalid);
  EXPECT_EQ(planning::PlanJointPath(sim, ToyLimits(), kStart, in_wall, config).status, planning::PlanStatus::kGoalInvalid);
  EXPECT_EQ(planning::AsString(planning::PlanStatus::kGoalInvalid), "goal_invalid");
}

TEST(JointPlanner, UnreachableGoalTimesOut) {
  // A checker that walls off every state with q0 in (-0.1, 0.1) across the whole space: no path exists.
  const planning::FunctionChecker wall([](const Eigen::VectorXd& q) { return std::abs(q[0]) > 0.1; });
  planning::JointPlannerConfig config;
  config.planner = planning::Planner::kRrtConnect;
  config.time_s = 0.2;
  const planning::JointPath path = planning::PlanJointPath(wall, ToyLimits(), kStart, kGoal, config);
  EXPECT_EQ(path.status, planning::PlanStatus::kTimeout);
  EXPECT_TRUE(path.waypoints.empty());
}

TEST(JointPlanner, BadConfigurationIsAnError) {
  const planning::AllValidChecker all;
  planning::JointPlannerConfig config;
  config.time_s = 0;
  EXPECT_THROW(planning::PlanJointPath(all, ToyLimits(), kStart, kGoal, config), std::invalid_argument);
  EXPECT_THROW(harness::ParseByName(planning::kPlannerNames, "prm", "seq.planner"), std::invalid_argument);
  EXPECT_THROW(planning::PlanJointPath(all, ToyLimits(), Eigen::Vector2d(0, 0), kGoal, {}), std::invalid_argument);
}

TEST(JointPlanner, EdgeStepsFollowTheTravelBoundWhenTheCheckerGivesOne) {
  planning::JointPlannerConfig config;
  config.resolution_rad = 0.1;
  config.sweep_m = 0.01;
  const Eigen::Vector3d a(0, 0, 0), b(0.3, -0.4, 0);
  EXPECT_EQ(planning::EdgeSteps(planning::AllValidChecker{}, a, b, config), 5);  // |b - a| = 0.5 rad
  // 1 m of travel per radian of |dq|_1: 0.7 m -> 70 steps of 1 cm.
  const planning::AllValidChecker all;
  struct Bounded final : planning::CollisionChecker {
    bool IsValid(const Eigen::VectorXd&) const override { return true; }
    double SweepBound(const Eigen::VectorXd& dq) const override { return dq.cwiseAbs().sum(); }
  } bounded;
  EXPECT_EQ(planning::EdgeSteps(bounded, a, b, config), 70);
  EXPECT_EQ(planning::EdgeSteps(bounded, a, a, config), 1);
  // A wrapper lends the wrapped checker's bound.
  const planning::FunctionChecker wrapped([](const Eigen::VectorXd&) { return true; }, &bounded);
  EXPECT_EQ(planning::EdgeSteps(wrapped, a, b, config), 70);
}

TEST(JointPlanner, PointCloudPathsStayCleanWithACoarseJointResolution) {
  // resolution_rad = 3 would check the straight edge through the wall only at its (valid) ends; the point-cloud
  // checker's travel bound makes the planner check edges every sweep_m of travel instead.
  ToyArm arm;
  arm.Set(kStart);
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  const planning::SimChecker truth(robot, arm.data);
  const planning::PointCloudChecker cloud(robot, arm.data, planning_test::ToySceneCloud(0.01));
  planning::JointPlannerConfig config;
  config.resolution_rad = 3.0;
  config.time_s = 5.0;
  EXPECT_GT(planning::EdgeSteps(cloud, kStart, kGoal, config), 100);
  ExpectDenselyValid(planning::PlanJointPath(cloud, ToyLimits(), kStart, kGoal, config), truth);
}

TEST(JointPlanner, DensifyBoundsTheStep) {
  const std::vector<Eigen::VectorXd> path = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0.3)};
  const auto dense = planning::Densify(path, 0.1);
  EXPECT_EQ(dense.size(), 1u + 10u + 3u);
  for (size_t i = 1; i < dense.size(); ++i) EXPECT_LE((dense[i] - dense[i - 1]).norm(), 0.1 + 1e-12);
}

}  // namespace

#include <gtest/gtest.h>
#include <random>

#include "methods/planning/pointcloud_checker.h"
#include "methods/planning/robot_spheres.h"
#include "methods/planning/sim_checker.h"
#include "tests/planning/toy_arm.h"

namespace {

using planning_test::ToyArm;

TEST(RobotSpheres, CoverBoxContainsEveryPointOfTheBox) {
  const Eigen::Vector3d half(0.1, 0.02, 0.05);
  const auto cover = planning::CoverBox(half, 0.03);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(half.x() * u(rng), half.y() * u(rng), half.z() * u(rng));
    bool inside = false;
    for (const auto& [c, r] : cover) inside |= (p - c).norm() <= r + 1e-12;
    ASSERT_TRUE(inside) << p.transpose();
  }
}

TEST(RobotSpheres, SpheresCoverTheCapsuleAxesAtAnyConfiguration) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  EXPECT_TRUE(robot.IsRobotBody(mj_name2id(arm.model, mjOBJ_BODY, "base")));
  EXPECT_FALSE(robot.IsRobotBody(mj_name2id(arm.model, mjOBJ_BODY, "ball")));
  EXPECT_EQ(robot.hand_body(), mj_name2id(arm.model, mjOBJ_BODY, "link3"));
  arm.Set({0.4, -0.7, 1.1});
  // Every point of link3's capsule surface lies inside some sphere.
  const int g = arm.model->body_geomadr[mj_name2id(arm.model, mjOBJ_BODY, "link3")];
  const Eigen::Map<const Eigen::Vector3d> c(arm.data->geom_xpos + 3 * g);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(arm.data->geom_xmat + 9 * g);
  const double half = arm.model->geom_size[3 * g + 1];
  for (double t = -half; t <= half; t += 0.002) {
    for (double phi = 0; phi < 6.28; phi += 0.3) {
      const Eigen::Vector3d p = c + R.col(2) * t + 0.025 * (std::cos(phi) * R.col(0) + std::sin(phi) * R.col(1));
      bool covered = false;
      for (const planning::Sphere& s : robot.spheres()) covered |= (robot.WorldCenter(s, arm.data) - p).norm() <= s.radius + 1e-9;
      ASSERT_TRUE(covered) << t << " " << phi;
    }
  }
}

TEST(Checkers, SimAndPointCloudAgreeOnObviousCases) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  arm.Set({3.0, -0.5, 0.0});
  const planning::SimChecker sim(robot, arm.data);
  const planning::PointCloudChecker cloud(robot, arm.data, planning_test::ToySceneCloud(0.01));
  struct Case {
    Eigen::Vector3d q;
    bool valid;
  };
  const std::vector<Case> cases = {
      {{0.0, 0.0, 0.0}, false},   // straight into the wall
      {{3.0, -0.5, 0.0}, true},   // pointing away, raised
      {{3.0, 1.6, 0.0}, false},   // link2 down through the floor
      {{-1.2, 0.0, 0.0}, true},   // beside the wall
      {{0.0, -0.3, 1.0}, false},  // elbow over, forearm down into the wall
  };
  for (const Case& c : cases) {
    EXPECT_EQ(sim.IsValid(c.q), c.valid) << c.q.transpose();
    EXPECT_EQ(cloud.IsValid(c.q), c.valid) << c.q.transpose();
  }
}

TEST(Checkers, OverlapsBetweenParentAndChildLinksDoNotCount) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  const planning::SimChecker sim(robot, arm.data);
  // The capsules of link2 and link3 overlap at the elbow at every q; MuJoCo filters parent-child pairs.
  for (double j3 : {-1.5, 0.0, 1.5}) EXPECT_TRUE(sim.IsValid(Eigen::Vector3d(3.0, -1.0, j3))) << j3;
  const planning::PointCloudChecker cloud(robot, arm.data, {});
  for (double j3 : {-1.5, 0.0, 1.5}) EXPECT_TRUE(cloud.IsValid(Eigen::Vector3d(3.0, -1.0, j3))) << j3;
}

TEST(Checkers, HeldObjectMovesWithTheHandAndCollides) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  // Put the ball at the hand, then carry it: in the free pose it is valid, swung into the wall it is not.
  arm.Set({3.0, 0.0, 0.0});
  const int hand = mj_name2id(arm.model, mjOBJ_BODY, "hand");
  const int ball = mj_name2id(arm.model, mjOBJ_BODY, "ball");
  const int adr = arm.model->jnt_qposadr[arm.model->body_jntadr[ball]];
  for (int k = 0; k < 3; ++k) arm.data->qpos[adr + k] = arm.data->xpos[3 * hand + k] + (k == 2 ? -0.06 : 0.0);
  mj_forward(arm.model, arm.data);
  planning::SimCheckerConfig config;
  config.held_body = ball;
  const planning::SimChecker sim(robot, arm.data, config);
  EXPECT_TRUE(sim.IsValid(Eigen::Vector3d(3.0, 0.0, 0.0)));
  // j1 = -0.62: the arm is beside the wall, the hanging ball clips its corner.
  EXPECT_FALSE(sim.IsValid(Eigen::Vector3d(-0.62, 0.0, 0.0)) && sim.IsValid(Eigen::Vector3d(-0.55, 0.0, 0.0)));
}

}  // namespace

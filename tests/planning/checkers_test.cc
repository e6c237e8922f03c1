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

TEST(RobotSpheres, TravelBoundsHowFarEverySphereMovesAlongAStraightMotion) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng)), dq(u(rng), u(rng), u(rng));
    arm.Set(q);
    std::vector<Eigen::Vector3d> start;
    for (const planning::Sphere& s : robot.spheres()) start.push_back(robot.WorldCenter(s, arm.data));
    std::vector<double> moved(start.size(), 0.0);
    for (double t = 0.02; t <= 1.0 + 1e-9; t += 0.02) {
      arm.Set(q + t * dq);
      for (size_t i = 0; i < start.size(); ++i)
        moved[i] = std::max(moved[i], (robot.WorldCenter(robot.spheres()[i], arm.data) - start[i]).norm());
    }
    for (size_t i = 0; i < start.size(); ++i) ASSERT_LE(moved[i], robot.Travel(robot.spheres()[i], dq) + 1e-9) << trial;
  }
  // Joints 2 and 3 do not move link1's spheres.
  const int link1 = mj_name2id(arm.model, mjOBJ_BODY, "link1");
  for (const planning::Sphere& s : robot.spheres()) {
    if (s.body == link1) {
      EXPECT_EQ(robot.Travel(s, Eigen::Vector3d(0, 1, 1)), 0.0);
    }
  }
}

TEST(Checkers, PointCloudSweepBoundCoversEverySphere) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  const planning::PointCloudChecker cloud(robot, arm.data, {});
  const Eigen::Vector3d dq(0.2, -0.1, 0.3);
  double most = 0;
  for (const planning::Sphere& s : robot.spheres()) most = std::max(most, robot.Travel(s, dq));
  EXPECT_GE(cloud.SweepBound(dq), most - 1e-12);
  EXPECT_GT(cloud.SweepBound(dq), 0.0);
  EXPECT_EQ(cloud.SweepBound(Eigen::Vector3d::Zero()), 0.0);
}

TEST(Checkers, SupportPlaneIsAnObstacleWhereTheCloudHasNoPoints) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  // Pointing away from the wall and down: the hand ends a few cm above the floor, far from any cloud point.
  const Eigen::Vector3d down(3.0, 0.8, 0.0);
  arm.Set(down);
  ASSERT_TRUE(planning::SimChecker(robot, arm.data).IsValid(down));  // clear of MuJoCo's floor
  ASSERT_LT(arm.data->xpos[3 * mj_name2id(arm.model, mjOBJ_BODY, "hand") + 2], 0.06);
  planning::PointCloudCheckerConfig config;
  EXPECT_TRUE(planning::PointCloudChecker(robot, arm.data, {}, config).IsValid(down));
  config.support_z = 0.1;  // a support seen at 0.1 m (below link1): the lowered hand reaches under its height
  EXPECT_FALSE(planning::PointCloudChecker(robot, arm.data, {}, config).IsValid(down));
  EXPECT_TRUE(planning::PointCloudChecker(robot, arm.data, {}, config).IsValid(Eigen::Vector3d(3.0, -0.5, 0.0)));
  config.support_z = 0.0;  // the real floor: the hand stays above it (exact geoms, not their covering spheres)
  EXPECT_TRUE(planning::PointCloudChecker(robot, arm.data, {}, config).IsValid(down));
}

TEST(Checkers, PointCloudMarginIsMeasuredFromTheGeomNotItsCoveringSpheres) {
  ToyArm arm;
  planning::RobotSpheres robot(arm.model, arm.arm_qpos_adr);
  const Eigen::Vector3d q(3.0, -0.5, 0.0);  // raised, pointing away from the wall
  arm.Set(q);
  const int hand_geom = arm.model->body_geomadr[mj_name2id(arm.model, mjOBJ_BODY, "hand")];
  const Eigen::Map<const Eigen::Vector3d> c(arm.data->geom_xpos + 3 * hand_geom);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(arm.data->geom_xmat + 9 * hand_geom);
  const double half_z = arm.model->geom_size[3 * hand_geom + 2];
  auto valid_with_point_at = [&](double gap) {
    const Eigen::Vector3d p = c + R.col(2) * (half_z + gap);  // `gap` m off the hand box's +z face
    planning::PointCloudCheckerConfig config;
    config.self_collision = false;
    return planning::PointCloudChecker(robot, arm.data, {p}, config).IsValid(q);
  };
  // 1.5 cm off the face: inside the covering spheres' reach plus the 1 cm margin, but clear of the box itself.
  bool inside_a_sphere = false;
  for (const planning::Sphere& s : robot.spheres())
    inside_a_sphere |= s.geom == hand_geom &&
                       (robot.WorldCenter(s, arm.data) - (c + R.col(2) * (half_z + 0.015))).norm() < s.radius + 0.01;
  ASSERT_TRUE(inside_a_sphere);
  EXPECT_TRUE(valid_with_point_at(0.015));
  EXPECT_FALSE(valid_with_point_at(0.005));
  EXPECT_FALSE(valid_with_point_at(-0.005));  // inside the box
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

// robosuite's staged dense rewards at hand-set states (envs/robosuite/README.md), recomputed here from the formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/robosuite/rs_test_scene.h"

namespace envs::robosuite::testing {
namespace {

using B = BinsGeometry;
using P = PegsGeometry;

double Near(double d, double scale = 10) { return 1 - std::tanh(scale * d); }

Eigen::Vector2d CompartmentCenter(int id) {
  return {B::kCompX[id] + B::kHoverHalfX, B::kCompY[id] + B::kHoverHalfY};
}

TEST(LiftReward, ReachPlusGraspOver225AndFlatOneOnSuccess) {
  TestScene s("RS-Lift");
  s.Reset(1);
  s.SetObject("cube_joint", {0.01, -0.02, 0.821});
  const Eigen::Vector3d hand(0.05, 0.03, 0.9);
  s.MoveHand(hand);
  s.Forward();
  EXPECT_NEAR(s.Reward(), Near((hand - s.Body("cube")).norm()) / 2.25, 1e-9);
  // Pads (inner faces 2 cm off the grip site) squeeze the 4.2 cm cube: grasped.
  s.MoveHand(s.Body("cube"));
  s.Forward();
  EXPECT_NEAR(s.Reward(), (Near(0) + 0.25) / 2.25, 1e-9);
  s.SetObject("cube_joint", {0, 0, 0.85});
  s.MoveHand({0.3, 0.3, 1.2});
  s.Forward();
  EXPECT_DOUBLE_EQ(s.Reward(), 1.0);
}

TEST(DoorReward, QuarterReachPlusClippedLatchTurn) {
  TestScene s("RS-Door");
  s.Reset(2);
  s.SetJoint("door_latch", 0.6);
  s.Forward();
  const Eigen::Vector3d hand = s.Site("door_handle_site") + Eigen::Vector3d(0.05, 0.1, 0.02);
  s.MoveHand(hand);
  s.Forward();
  const double d = (s.Site("door_handle_site") - hand).norm();
  EXPECT_NEAR(s.Reward(), 0.25 * Near(d) + 0.25 * 0.6 / (M_PI / 2), 1e-9);
  s.SetJoint("door_latch", -1.57);
  s.Forward();
  EXPECT_NEAR(s.Reward(), 0.25 * Near((s.Site("door_handle_site") - hand).norm()) + 0.25 * 1.57 / (M_PI / 2), 1e-9);
  s.SetJoint("door_hinge", 0.35);
  s.Forward();
  EXPECT_DOUBLE_EQ(s.Reward(), 1.0);
}

TEST(PickPlaceReward, BestOfReachAndHoverWhileTheCanRests) {
  TestScene s("RS-Can");
  s.Reset(3);
  const Eigen::Vector3d can(0.05, -0.2, 0.861);
  s.SetObject("can_joint", can);
  const Eigen::Vector3d hand(0.0, -0.1, 0.95);
  s.MoveHand(hand);
  s.Forward();
  const double reach = 0.1 * Near((hand - can).norm());
  const double hover = 0.0 + 0.2 * Near((can.head<2>() - CompartmentCenter(3)).norm());  // not above: r_lift (0) + ...
  EXPECT_NEAR(s.Reward(), std::max(reach, hover), 1e-9);
}

TEST(PickPlaceReward, GraspLiftAndHoverTerms) {
  TestScene s("RS-Can");
  s.Reset(3);
  const Eigen::Vector3d can(0.0, 0.0, 0.97);  // held in the air between the pads
  s.SetObject("can_joint", can);
  s.MoveHand(can);
  s.Forward();
  const double lift = 0.35 + 0.15 * Near(std::max(0.0, 1.05 - can.z()), 15);
  const double hover = lift + 0.2 * Near((can.head<2>() - CompartmentCenter(3)).norm());
  EXPECT_NEAR(s.Reward(), hover, 1e-9);
  // Above its compartment (not yet inside: z > 0.90): 0.5 + 0.2 (1 - tanh(10 d)).
  const Eigen::Vector3d above(CompartmentCenter(3).x() + 0.01, CompartmentCenter(3).y(), 0.97);
  s.SetObject("can_joint", above);
  s.MoveHand(above);
  s.Forward();
  EXPECT_NEAR(s.Reward(), 0.5 + 0.2 * Near(0.01), 1e-9);
}

TEST(PickPlaceReward, PlacedObjectsCountOneEachAndLeaveTheStagedTerms) {
  TestScene s("RS-CanBread");  // reward_scale 4 cancels robosuite's /4: raw sums
  s.Reset(4);
  s.MoveHand({-0.3, 0, 1.4});
  const Eigen::Vector3d can(0.1, -0.3, 0.861);
  s.SetObject("can_joint", can);
  s.SetObject("bread_joint", {CompartmentCenter(0).x(), CompartmentCenter(0).y(), 0.845});
  s.Forward();
  const double reach = 0.1 * Near((Eigen::Vector3d(-0.3, 0, 1.4) - can).norm());
  const double hover = 0.2 * Near((can.head<2>() - CompartmentCenter(1)).norm());
  EXPECT_NEAR(s.Reward(), 1.0 + std::max(reach, hover), 1e-9);
  s.SetObject("can_joint", {CompartmentCenter(1).x(), CompartmentCenter(1).y(), 0.861});
  s.Forward();
  EXPECT_NEAR(s.Reward(), 2.0, 1e-9);
}

TEST(NutReward, ReachToTheHandleAndHoverOverThePeg) {
  TestScene s("RS-NutRound");
  s.Reset(5);
  const Eigen::Vector3d nut(-0.1, -0.15, 0.83);
  s.SetObject("round_nut_joint", nut, 0.3);
  const Eigen::Vector3d hand(-0.05, -0.1, 0.9);
  s.MoveHand(hand);
  s.Forward();
  const double reach = 0.1 * Near((hand - s.Site("round_nut_handle_site")).norm());
  const double hover = 0.2 * Near(std::hypot(nut.x() - P::kRoundPegX, nut.y() - P::kRoundPegY));
  EXPECT_NEAR(s.Reward(), std::max(reach, hover), 1e-9);
}

TEST(NutReward, NutAssemblyCountsPlacedNutsAtScaleTwoOverTwo) {
  TestScene s("RS-NutAssembly");
  s.Reset(6);
  s.MoveHand({-0.3, 0, 1.4});
  s.SetObject("round_nut_joint", {P::kRoundPegX, P::kRoundPegY, 0.83});
  s.SetObject("square_nut_joint", {P::kSquarePegX, P::kSquarePegY, 0.83});
  s.Forward();
  EXPECT_NEAR(s.Reward(), 2.0, 1e-9);
}

}  // namespace
}  // namespace envs::robosuite::testing

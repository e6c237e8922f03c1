#include "methods/seq/stage_end.h"

#include <gtest/gtest.h>

#include "methods/seq/target.h"

namespace {

using methods::seq::Condition;
using methods::seq::StageView;

StageView Resting() {
  StageView v;
  v.object_start_w = {0.1, -0.2, 0.86};
  v.object_pos_w = v.object_start_w;
  v.grip_pos_w = v.object_pos_w;
  return v;
}

TEST(StageEnd, GraspNeedsBothLiftAndCage) {
  const auto grasp = methods::seq::ConditionEnd(Condition::kGrasp);
  StageView v = Resting();
  v.object_caged = true;
  EXPECT_FALSE(grasp(v));  // caged but not lifted
  v.object_pos_w.z() += 0.009;
  EXPECT_FALSE(grasp(v));  // 9 mm is not more than 1 cm
  v.object_pos_w.z() += 0.002;
  EXPECT_TRUE(grasp(v));
  v.object_caged = false;
  EXPECT_FALSE(grasp(v));  // tossed: lifted but not caged
}

TEST(StageEnd, PlaceNeedsRegionReleaseAndGripperAway) {
  const auto place = methods::seq::ConditionEnd(Condition::kPlace);
  StageView v = Resting();
  v.region_center_w = {0.1975, 0.4025, 0.85};
  v.region_half_extent = {0.0975, 0.1225, 0.05};
  v.object_pos_w = {0.20, 0.40, 0.86};
  v.grip_pos_w = v.object_pos_w + Eigen::Vector3d(0, 0, 0.10);
  EXPECT_TRUE(place(v));
  v.object_caged = true;
  EXPECT_FALSE(place(v));  // still held
  v.object_caged = false;
  v.grip_pos_w = v.object_pos_w + Eigen::Vector3d(0, 0, 0.03);
  EXPECT_FALSE(place(v));  // gripper not away (robosuite: > 4.24 cm)
  v.grip_pos_w = v.object_pos_w + Eigen::Vector3d(0, 0, 0.10);
  v.object_pos_w.y() = 0.2;
  EXPECT_FALSE(place(v));  // outside the compartment
}

TEST(StageEnd, ArticulationConditionsUseTheirThresholds) {
  StageView v = Resting();
  v.joint_angle = 0.31;
  EXPECT_TRUE(methods::seq::ConditionEnd(Condition::kOpen)(v));
  EXPECT_FALSE(methods::seq::ConditionEnd(Condition::kClose)(v));
  v.joint_start = 0.0;
  v.joint_angle = 0.6;
  EXPECT_TRUE(methods::seq::ConditionEnd(Condition::kTurn)(v));
  v.object_pos_w.x() += 0.06;
  EXPECT_TRUE(methods::seq::ConditionEnd(Condition::kPush)(v));
}

TEST(StageEnd, ConditionOrTimeoutCombines) {
  const auto end = methods::seq::Or(methods::seq::ConditionEnd(Condition::kGrasp), methods::seq::Timeout(25));
  EXPECT_EQ(end.name(), "or(grasp, timeout(25))");
  StageView v = Resting();
  v.stage_steps = 24;
  EXPECT_FALSE(end(v));
  v.stage_steps = 25;
  EXPECT_TRUE(end(v));
  const auto timeout_only = methods::seq::Timeout(25);
  v.stage_steps = 3;
  v.object_caged = true;
  v.object_pos_w.z() += 0.05;
  EXPECT_TRUE(end(v));
  EXPECT_FALSE(timeout_only(v));
  EXPECT_FALSE(methods::seq::And(methods::seq::ConditionEnd(Condition::kGrasp), timeout_only)(v));
  EXPECT_THROW(methods::seq::Timeout(0), std::invalid_argument);
}

TEST(StageEnd, ConditionNamesRoundTrip) {
  for (const char* name : {"grasp", "place", "push", "open", "close", "turn"})
    EXPECT_EQ(methods::seq::AsString(methods::seq::ConditionFromString(name)), name);
  EXPECT_THROW(methods::seq::ConditionFromString("lift"), std::invalid_argument);
}

TEST(Target, TopGraspTurnsTheHandAcrossTheObject) {
  const Eigen::Quaterniond down(0, 1, 0, 0);  // x forward, z down: a top-down gripper
  const auto rule = methods::seq::RuleFor("RS-NutSquare", Condition::kGrasp);
  EXPECT_EQ(rule.orientation, methods::seq::Orientation::kTopGrasp);
  EXPECT_EQ(rule.site_suffix, "_handle_site");
  const auto pose = methods::seq::ApplyRule(rule, {0.1, 0.1, 0.83}, 0.3, down);
  EXPECT_TRUE(pose.pos_w.isApprox(Eigen::Vector3d(0.1, 0.1, 0.86)));
  // The hand's yaw is object yaw + pi/2 modulo a half turn; its approach axis stays vertical.
  const double yaw = methods::seq::YawOf(pose.quat_w);
  EXPECT_NEAR(std::remainder(yaw - (0.3 + M_PI / 2), M_PI), 0.0, 1e-9);
  EXPECT_TRUE((pose.quat_w * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
}

TEST(Target, PickPlaceRulesFollowTheOfficialOffsets) {
  const Eigen::Quaterniond q(0, 1, 0, 0);
  const auto grasp = methods::seq::ApplyRule(methods::seq::RuleFor("RS-Can", Condition::kGrasp), {0.1, -0.2, 0.86}, 1.0, q);
  EXPECT_TRUE(grasp.pos_w.isApprox(Eigen::Vector3d(0.1, -0.2, 0.86)));  // object centre, reset orientation
  EXPECT_TRUE(grasp.quat_w.isApprox(q));
  const auto place = methods::seq::ApplyRule(methods::seq::RuleFor("RS-Can", Condition::kPlace), {0.1975, 0.4025, 0.85}, 0, q);
  EXPECT_NEAR(place.pos_w.z(), 0.925, 1e-12);  // official: bin centre 0.80 + 0.125
  const auto cereal = methods::seq::ApplyRule(methods::seq::RuleFor("RS-Cereal", Condition::kGrasp), {0, 0, 0.9}, 0, q);
  EXPECT_NEAR(cereal.pos_w.z(), 0.98, 1e-12);
}

}  // namespace

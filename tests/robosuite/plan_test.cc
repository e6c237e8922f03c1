// The App. G plan of every task grounds in its TaskInfo, and executing it by hand (each grasped object put
// into the region its place step names) satisfies the success test.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/robosuite/rs_test_scene.h"

namespace envs::robosuite::testing {
namespace {


template <typename T>
int IndexWithLabel(const std::vector<T>& items, const std::string& label) {
  for (size_t i = 0; i < items.size(); ++i)
    if (std::find(items[i].labels.begin(), items[i].labels.end(), label) != items[i].labels.end())
      return static_cast<int>(i);
  return -1;
}

class PlanTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PlanTest, EveryPlanStepGroundsToAnObjectOrRegion) {
  TestScene s(GetParam());
  ASSERT_FALSE(s.info().plan.empty());
  for (const PlanStep& step : s.info().plan) {
    const bool grounded = IndexWithLabel(s.info().objects, step.region) >= 0 ||
                          IndexWithLabel(s.info().regions, step.region) >= 0;
    EXPECT_TRUE(grounded) << GetParam() << ": '" << step.region << "' names nothing";
  }
}

TEST_P(PlanTest, PlacingAsThePlanSaysSucceeds) {
  TestScene s(GetParam());
  const TaskInfo& info = s.info();
  if (info.plan.size() < 2) GTEST_SKIP() << "single grasp step";
  s.Reset(11);
  s.MoveHand({-0.3, 0, 1.4});
  for (size_t k = 0; k + 1 < info.plan.size(); k += 2) {
    ASSERT_EQ(info.plan[k].condition, "grasp");
    ASSERT_EQ(info.plan[k + 1].condition, "place");
    const int object = IndexWithLabel(info.objects, info.plan[k].region);
    const int region = IndexWithLabel(info.regions, info.plan[k + 1].region);
    ASSERT_GE(object, 0);
    ASSERT_GE(region, 0);
    Eigen::Vector3d target = info.regions[region].center_w;
    target.z() = info.suite == "robosuite" && info.regions[region].name.rfind("compartment", 0) == 0 ? 0.86 : 0.83;
    s.SetObject(info.objects[object].name + "_joint", target);
  }
  s.Forward();
  EXPECT_TRUE(s.Success()) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(AllTasks, PlanTest, ::testing::ValuesIn(RobosuiteTaskNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

}  // namespace
}  // namespace envs::robosuite::testing

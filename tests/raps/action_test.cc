// The flat action: the library's layout, argmax dispatch over the enabled primitives, scaled and clipped args,
// RAPS's exploration, and the raps.primitives list.
#include <gtest/gtest.h>

#include <set>

#include "methods/raps/action.h"
#include "tests/raps/raps_test_util.h"

namespace methods::raps {
namespace {

using testing::Index;

std::vector<int> All() {
  std::vector<int> all;
  for (int i = 0; i < RobosuiteLibrary().num_primitives(); ++i) all.push_back(i);
  return all;
}

// Every arg slot belongs to exactly one primitive.
void ExpectSlotsPartitioned(const Library& lib) {
  std::vector<int> owner(lib.arg_dim, -1);
  for (int i = 0; i < lib.num_primitives(); ++i) {
    const PrimitiveSpec& p = lib.primitives[i];
    for (int j = p.arg_offset; j < p.arg_offset + p.arg_count; ++j) {
      ASSERT_LT(j, lib.arg_dim) << lib.suite << " " << p.name;
      EXPECT_EQ(owner[j], -1) << lib.suite << " " << p.name << " shares slot " << j;
      owner[j] = i;
    }
  }
  for (int j = 0; j < lib.arg_dim; ++j) EXPECT_GE(owner[j], 0) << lib.suite << " slot " << j << " unused";
}

TEST(RobosuiteLibrary, HasTenPrimitivesOverTenArgSlots) {
  const Library& lib = RobosuiteLibrary();
  EXPECT_EQ(lib.num_primitives(), 10);
  EXPECT_EQ(lib.arg_dim, 10);
  ExpectSlotsPartitioned(lib);
  EXPECT_EQ(lib.primitives[Index("move_delta_ee_pose")].arg_count, 3);
  EXPECT_EQ(lib.primitives[Index("lift")].arg_offset, 4);
  EXPECT_EQ(LibraryForSuite("robosuite"), &lib);
  EXPECT_EQ(LibraryForSuite("kitchen"), nullptr);
}

TEST(MetaWorldLibrary, HasTenPrimitivesOverTwelveArgSlots) {
  const Library& lib = MetaWorldLibrary();
  EXPECT_EQ(lib.num_primitives(), 10);
  EXPECT_EQ(lib.arg_dim, 12);
  ExpectSlotsPartitioned(lib);
  const std::vector<std::pair<std::string, int>> offsets = {
      {"move_delta_ee_pose", 0}, {"top_x_y_grasp", 3}, {"lift", 6},          {"drop", 7},
      {"move_left", 8},          {"move_right", 9},    {"move_forward", 10}, {"move_backward", 11}};
  for (const auto& [name, offset] : offsets) EXPECT_EQ(lib.primitives[Index(name, lib)].arg_offset, offset) << name;
  EXPECT_EQ(lib.primitives[Index("top_x_y_grasp", lib)].arg_count, 3);
  EXPECT_EQ(lib.primitives[Index("open_gripper", lib)].arg_count, 0);
  EXPECT_EQ(LibraryForSuite("metaworld"), &lib);
  // RAPS's step budgets: 300 sim steps per goto and close, 200 per open, 5 sim steps per env step.
  EXPECT_EQ(lib.caps.goto_steps, 60);
  EXPECT_EQ(lib.caps.close_steps, 60);
  EXPECT_EQ(lib.caps.open_steps, 40);
}

TEST(DecodeAction, ArgmaxPicksThePrimitiveAndItsSlice) {
  const Library& lib = RobosuiteLibrary();
  for (int want = 0; want < lib.num_primitives(); ++want) {
    std::vector<float> a(lib.action_dim(), 0.0f);
    a[want] = 0.5f;
    a[(want + 1) % lib.num_primitives()] = 0.4f;
    EXPECT_EQ(DecodeAction(a, lib, All(), 1.0).primitive, want);
  }
  // The args are clipped to [-1, 1], then scaled.
  std::vector<float> a(lib.action_dim(), 0.0f);
  a[Index("lift")] = 1;
  a[lib.num_primitives() + 4] = 3.0f;
  a[lib.num_primitives() + 5] = -0.5f;
  const Decoded d = DecodeAction(a, lib, All(), 0.2);
  EXPECT_EQ(d.primitive, Index("lift"));
  EXPECT_DOUBLE_EQ(d.args[4], 0.2);
  EXPECT_NEAR(d.args[5], -0.1, 1e-7);
}

TEST(DecodeAction, OnlyEnabledPrimitivesArePicked) {
  const Library& lib = RobosuiteLibrary();
  std::vector<float> a(lib.action_dim(), 0.0f);
  a[Index("drop")] = 0.9f;
  a[Index("lift")] = 0.2f;
  EXPECT_EQ(DecodeAction(a, lib, {Index("lift"), Index("top_grasp")}, 1.0).primitive, Index("lift"));
  EXPECT_THROW(DecodeAction(std::vector<float>(5, 0.0f), lib, All(), 1.0), std::invalid_argument);
  EXPECT_THROW(DecodeAction(a, lib, {}, 1.0), std::invalid_argument);
}

TEST(Explore, RandomPrimitiveAtItsRateAndNoisyClippedArgs) {
  const Library& lib = RobosuiteLibrary();
  const int k = lib.num_primitives();
  int replaced = 0;
  std::set<int> picked;
  const int n = 4000;
  for (int step = 0; step < n; ++step) {
    std::vector<float> a(lib.action_dim(), 0.0f);
    a[0] = 0.9f;  // the agent's choice: move_delta_ee_pose
    a[k] = 0.95f;
    Explore(&a, lib, All(), 0.3, 0.3, 7, step);
    const int p = DecodeAction(a, lib, All(), 1.0).primitive;
    if (a[0] != 0.9f) {
      ++replaced;
      picked.insert(p);
    }
    for (int j = 0; j < lib.arg_dim; ++j) ASSERT_LE(std::abs(a[k + j]), 1.0f);
  }
  EXPECT_NEAR(static_cast<double>(replaced) / n, 0.3, 0.03);
  EXPECT_EQ(picked.size(), static_cast<size_t>(k)) << "every primitive should be drawn";
  // Same (seed, step): same draw; another step: another one.
  std::vector<float> a(lib.action_dim(), 0.1f), b = a, c = a;
  Explore(&a, lib, All(), 0.3, 0.3, 7, 11);
  Explore(&b, lib, All(), 0.3, 0.3, 7, 11);
  Explore(&c, lib, All(), 0.3, 0.3, 7, 12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(PrimitiveSelection, NamesAndArgumentCountsMustFitTheLibrary) {
  const Library& lib = RobosuiteLibrary();
  EXPECT_EQ(ParsePrimitiveSelection("all", lib).enabled.size(), 10u);
  const PrimitiveSelection ok = ParsePrimitiveSelection("lift:1, top_grasp,move_delta_ee_pose:3", lib);
  EXPECT_TRUE(ok.error.empty()) << ok.error;
  EXPECT_EQ(ok.enabled, (std::vector<int>{Index("move_delta_ee_pose"), Index("top_grasp"), Index("lift")}));
  EXPECT_NE(ParsePrimitiveSelection("lift,top_x_y_grasp", lib).error.find("unknown robosuite primitive 'top_x_y_grasp'"),
            std::string::npos);
  EXPECT_NE(ParsePrimitiveSelection("lift:2", lib).error.find("takes 1 argument(s), not '2'"), std::string::npos);
  EXPECT_NE(ParsePrimitiveSelection("lift,lift", lib).error.find("twice"), std::string::npos);
  EXPECT_FALSE(ParsePrimitiveSelection("", lib).error.empty());
}

}  // namespace
}  // namespace methods::raps

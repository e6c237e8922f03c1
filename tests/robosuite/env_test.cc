// Every registered robosuite task through the full Env (robot + OSC + task): deterministic per seed, randomized
// across seeds, not solved at reset, and its TaskInfo fully bound (dm_control suite_test.py style).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "envs/registry.h"
#include "envs/robosuite/robosuite_tasks.h"

namespace envs::robosuite {
namespace {

std::vector<double> Snapshot(const Env& env, const Obs& obs) {
  std::vector<double> v(obs.ee_pos_w.data(), obs.ee_pos_w.data() + 3);
  v.insert(v.end(), obs.joint_pos.data(), obs.joint_pos.data() + obs.joint_pos.size());
  for (const ObjectState& o : env.GetState().objects) {
    v.insert(v.end(), o.pos_w.data(), o.pos_w.data() + 3);
    v.insert(v.end(), o.quat_w.coeffs().data(), o.quat_w.coeffs().data() + 4);
  }
  for (const auto& [name, q] : env.GetState().joints) v.push_back(q);
  return v;
}

std::vector<std::vector<double>> Rollout(Env* env, uint64_t seed, int steps) {
  std::vector<std::vector<double>> trajectory = {Snapshot(*env, env->Reset(seed))};
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < steps; ++t) {
    Eigen::VectorXd a(7);
    for (int i = 0; i < 7; ++i) a[i] = u(rng);
    const StepResult r = env->Step(a);
    EXPECT_FALSE(r.terminated) << r.error;
    trajectory.push_back(Snapshot(*env, r.obs));
    trajectory.back().push_back(r.reward);
  }
  return trajectory;
}

class RegisteredTask : public ::testing::TestWithParam<std::string> {};

TEST_P(RegisteredTask, SameSeedGivesIdenticalTrajectory) {
  auto a = MakeEnv(GetParam());
  auto b = MakeEnv(GetParam());
  EXPECT_EQ(Rollout(a.get(), 5, 8), Rollout(b.get(), 5, 8));
  EXPECT_EQ(Rollout(a.get(), 5, 8), Rollout(a.get(), 5, 8)) << "a second reset of the same env";
}

TEST_P(RegisteredTask, InitialStateIsRandomized) {
  auto env = MakeEnv(GetParam());
  env->Reset(1);
  const State first = env->GetState();
  env->Reset(2);
  const State second = env->GetState();
  ASSERT_EQ(first.objects.size(), second.objects.size());
  double moved = 0;
  for (size_t i = 0; i < first.objects.size(); ++i)
    moved = std::max(moved, (first.objects[i].pos_w - second.objects[i].pos_w).norm());
  EXPECT_GT(moved, 1e-4) << "object poses do not depend on the seed";
}

TEST_P(RegisteredTask, NotSolvedAtResetOver50Seeds) {
  auto env = MakeEnv(GetParam());
  for (uint64_t seed = 0; seed < 50; ++seed) {
    env->Reset(seed);
    EXPECT_FALSE(env->Success()) << "seed " << seed;
  }
}

// How far each object falls once the simulation runs after a reset (robosuite's placement): the nuts start 6 cm
// above the table and drop, the Lift cube 1 cm, the PickPlace objects sit at most 5 mm above where they rest. The first
// stage target is read at reset, before any fall (methods/seq/README.md, "Place targets").
TEST_P(RegisteredTask, ObjectsSettleByTheirKnownDropAfterReset) {
  auto env = MakeEnv(GetParam());
  const bool nut = GetParam().rfind("RS-Nut", 0) == 0;
  const double drop = nut ? 0.06 : GetParam() == "RS-Lift" ? 0.01 : 0.0;
  for (uint64_t seed = 0; seed < 3; ++seed) {
    env->Reset(seed);
    const State before = env->GetState();
    for (int t = 0; t < 40; ++t) env->Step(Eigen::VectorXd::Zero(7));
    const State after = env->GetState();
    for (size_t i = 0; i < before.objects.size(); ++i) {
      if (!env->task().objects[i].movable) continue;  // bins, pegs, the door
      const double fell = before.objects[i].pos_w.z() - after.objects[i].pos_w.z();
      EXPECT_NEAR(fell, drop, 0.006) << env->task().objects[i].name << " seed " << seed;
    }
  }
}

TEST_P(RegisteredTask, TaskInfoIsBound) {
  auto env = MakeEnv(GetParam());
  const TaskInfo& info = env->task();
  const std::map<std::string, int> horizons = {
      {"RS-Lift", 25},       {"RS-Door", 25},        {"RS-Can", 50},         {"RS-Milk", 50},
      {"RS-Cereal", 50},     {"RS-Bread", 50},       {"RS-NutRound", 50},    {"RS-NutSquare", 50},
      {"RS-CanBread", 100},  {"RS-CerealMilk", 100}, {"RS-NutAssembly", 100}};
  EXPECT_EQ(info.horizon, horizons.at(GetParam()));
  EXPECT_EQ(info.action_dim, 7);
  EXPECT_EQ(info.suite, "robosuite");
  EXPECT_FALSE(info.description.empty());
  for (const ObjectInfo& o : info.objects) {
    EXPECT_GE(o.body_id, 0) << o.name;
    EXPECT_FALSE(o.geom_ids.empty()) << o.name;
    EXPECT_FALSE(o.labels.empty()) << o.name;
  }
  for (const RegionInfo& r : info.regions) {
    ASSERT_GE(r.object_index, 0) << r.name;
    ASSERT_LT(r.object_index, static_cast<int>(info.objects.size())) << r.name;
    EXPECT_GT(r.half_extent.minCoeff(), 0) << r.name;
  }
}

INSTANTIATE_TEST_SUITE_P(AllTasks, RegisteredTask, ::testing::ValuesIn(RobosuiteTaskNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

TEST(Registry, EveryRobosuiteTaskIsRegistered) {
  for (const std::string& name : RobosuiteTaskNames()) EXPECT_TRUE(HasTask(name)) << name;
  EXPECT_EQ(RobosuiteTaskNames().size(), 11u);
}

TEST(Registry, UnknownTaskNamesTheNearestOne) {
  try {
    MakeEnv("RS-Cann");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'RS-Can'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace envs::robosuite

// The robosuite library can express RS-Lift and RS-Can: a scripted primitive sequence (from privileged object and
// region poses) solves each on >= 90% of 50 seeds, run through the RAPS env wrapper (horizon in primitives).
#include <gtest/gtest.h>

#include <cstdio>

#include "methods/raps/raps_env.h"
#include "tests/raps/raps_test_util.h"

namespace methods::raps {
namespace {

using testing::ActionFor;
using testing::Call;
using testing::MakeCall;

constexpr double kHover = 0.10;   // above the object's origin before top_grasp, m
constexpr double kCarryZ = 1.05;  // carry height over the bin walls (0.90 m), m
constexpr int kSeeds = 50;

int ObjectNamed(const envs::TaskInfo& task, const std::string& label) {
  for (size_t i = 0; i < task.objects.size(); ++i)
    for (const std::string& l : task.objects[i].labels)
      if (l == label) return static_cast<int>(i);
  ADD_FAILURE() << task.name << " has no object labelled " << label;
  return 0;
}

const envs::RegionInfo& RegionNamed(const envs::TaskInfo& task, const std::string& label) {
  for (const envs::RegionInfo& r : task.regions)
    for (const std::string& l : r.labels)
      if (l == label) return r;
  ADD_FAILURE() << task.name << " has no region labelled " << label;
  return task.regions.front();
}

// The next call of the script: grasp the plan's first object from above; lift; for a place stage carry it over the
// region's centre and open. Closed loop: each call reads the pose the previous one left.
Call NextCall(RapsAgentEnv& env, int k) {
  const envs::TaskInfo& task = env.env().task();
  const Eigen::Vector3d ee = env.last_obs().ee_pos_w;
  const Eigen::Vector3d obj = env.env().GetState().objects[ObjectNamed(task, task.plan[0].region)].pos_w;
  switch (k) {
    case 0: return MakeCall("move_delta_ee_pose", {obj.x() - ee.x(), obj.y() - ee.y(), obj.z() + kHover - ee.z()});
    case 1: return MakeCall("open_gripper", {});
    case 2: return MakeCall("top_grasp", {ee.z() - obj.z()});
    case 3: return MakeCall("lift", {(task.plan.size() > 1 ? kCarryZ : ee.z() + 0.15) - ee.z()});
    default: break;
  }
  if (task.plan.size() < 2) return MakeCall("lift", {0.0});
  const Eigen::Vector3d goal = RegionNamed(task, task.plan[1].region).center_w;
  if (k == 4) return MakeCall("move_delta_ee_pose", {goal.x() - ee.x(), goal.y() - ee.y(), 0.0});
  return MakeCall("open_gripper", {});
}

double ScriptedSuccessRate(const std::string& task_name) {
  RapsEnvOptions opt;
  RapsAgentEnv env(envs::MakeEnv(task_name), opt);
  int solved = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    env.Reset(1000 + seed);
    bool success = false;
    for (int k = 0; k < env.horizon(); ++k) {
      const rl::AgentStep s = env.Step(ActionFor(NextCall(env, k)));
      success = success || s.success;
      if (success || s.truncated || s.terminated) break;
    }
    solved += success ? 1 : 0;
  }
  const double rate = static_cast<double>(solved) / kSeeds;
  std::printf("[ scripted ] %s: %d of %d seeds solved (%.2f)\n", task_name.c_str(), solved, kSeeds, rate);
  ::testing::Test::RecordProperty(task_name + "_scripted_success", std::to_string(rate));
  return rate;
}

TEST(ScriptedPrimitives, SolveRsLift) { EXPECT_GE(ScriptedSuccessRate("RS-Lift"), 0.9); }
TEST(ScriptedPrimitives, SolveRsCan) { EXPECT_GE(ScriptedSuccessRate("RS-Can"), 0.9); }

}  // namespace
}  // namespace methods::raps

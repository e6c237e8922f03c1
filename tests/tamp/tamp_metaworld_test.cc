// tamp on the Meta-World Sawyer: pick/place problems for MW-BinPick and MW-Assembly (fixed-orientation grasps,
// mocap execution), and a recorded fail.no_problem for the tasks without one.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "envs/registry.h"
#include "harness/api/recorder.h"
#include "methods/method.h"
#include "methods/tamp/domain.h"
#include "methods/tamp/tamp_config.h"
#include "methods/tamp/tamp_method.h"

namespace {

class MemRecorder final : public harness::Recorder {
 public:
  void Curve(const harness::CurvePoint& p) override { curve.push_back(p); }
  void Episode(const harness::EpisodeRecord&) override {}
  void Metric(const std::string& key, int64_t step, double value) override { metrics[key][step] = value; }
  std::string CheckpointDir() const override { return "/tmp"; }
  bool StopRequested() const override { return false; }
  std::vector<harness::CurvePoint> curve;
  std::map<std::string, std::map<int64_t, double>> metrics;
};

harness::ParamSet Defaults() {
  std::map<std::string, harness::ParamValue> values;
  for (const auto& spec : methods::TampMethod().params) values[spec.name] = spec.default_value;
  return harness::ParamSet(values);
}

TEST(TampMetaWorld, ProblemsOfBinPickAndAssembly) {
  const std::map<std::string, std::string> goals = {{"MW-BinPick", "In(cube,blue_bin)"},
                                                    {"MW-Assembly", "On(wrench,peg)"}};
  for (const auto& [task, goal] : goals) {
    const auto env = envs::MakeEnv(task);
    env->Reset(0);
    const methods::tamp::Problem p = methods::tamp::TaskProblem(env->task(), env->GetState());
    EXPECT_EQ(p.goal, methods::tamp::AtomSet{goal}) << task;
    const auto plans = methods::tamp::FindPlans(p, 4);
    ASSERT_FALSE(plans.empty()) << task;
    EXPECT_EQ(plans[0].size(), 2u) << task;  // pick, place
  }
  EXPECT_FALSE(methods::tamp::HasTaskProblem("MW-Hammer"));
  EXPECT_FALSE(methods::tamp::HasTaskProblem("MW-Disassemble"));
}

class TampMetaWorldEpisodes : public ::testing::TestWithParam<std::string> {};

TEST_P(TampMetaWorldEpisodes, ThreeOfThreeSeedsSucceedWithinTheHorizon) {
  const auto env = envs::MakeEnv(GetParam());
  const auto config = methods::tamp::TampParamTable().Read(Defaults());
  for (uint64_t seed : {0, 1, 2}) {
    const methods::tamp::TampEpisode ep = methods::tamp::RunTampEpisode(*env, seed, config);
    EXPECT_TRUE(ep.outcome.success) << "seed " << seed << ": " << ep.failure << " after " << ep.outcome.length
                                    << " steps: " << ep.trace;
    EXPECT_LE(ep.outcome.length, env->task().horizon);
  }
}

INSTANTIATE_TEST_SUITE_P(Tasks, TampMetaWorldEpisodes, ::testing::Values("MW-BinPick", "MW-Assembly"),
                         [](const auto& info) {
                           std::string name = info.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

// MW-Hammer has no problem (a tool push is not in the domain): a cell of it stores its curve point, every
// episode's fail.no_problem and tamp.no_problem = 1, and does not throw.
TEST(TampMetaWorld, HammerCellRecordsNoProblemForEveryEpisode) {
  methods::CellContext ctx;
  ctx.task = "MW-Hammer";
  ctx.seed = 0;
  ctx.params = Defaults();
  ctx.budget.name = "test";
  ctx.budget.eval_episodes = 3;
  ctx.budget.eval_every = 1;
  ctx.make_env = envs::MakeEnvFactory("MW-Hammer");
  MemRecorder rec;
  methods::TampMethod().make()->Run(ctx, rec);
  ASSERT_EQ(rec.curve.size(), 1u);
  EXPECT_EQ(rec.curve[0].success_rate, 0.0);
  EXPECT_EQ(rec.metrics["fail.no_problem"].size(), 3u);
  EXPECT_EQ(rec.metrics["tamp.no_problem"].at(0), 1.0);
}

}  // namespace

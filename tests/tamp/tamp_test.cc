// The `tamp` method: symbolic search on every robosuite problem, samplers, one real episode, one cell.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <stdexcept>
#include <string>

#include "envs/registry.h"
#include "harness/api/recorder.h"
#include "methods/manipulation/pose_control.h"
#include "methods/tamp/domain.h"
#include "methods/tamp/planner.h"
#include "methods/tamp/tamp_config.h"
#include "methods/tamp/tamp_method.h"
#include "tests/harness/param_table_checks.h"

namespace {

using methods::tamp::Action;
using methods::tamp::FindPlans;
using methods::tamp::OpKind;

class MemRecorder final : public harness::Recorder {
 public:
  void Curve(const harness::CurvePoint& p) override { curve.push_back(p); }
  void Episode(const harness::EpisodeRecord& e) override { episodes.push_back(e); }
  void Metric(const std::string& key, int64_t step, double value) override { metrics[key][step] = value; }
  std::string CheckpointDir() const override { return "/tmp"; }
  bool StopRequested() const override { return false; }
  std::vector<harness::CurvePoint> curve;
  std::vector<harness::EpisodeRecord> episodes;
  std::map<std::string, std::map<int64_t, double>> metrics;
};

std::string Names(const std::vector<Action>& plan) {
  std::string s;
  for (const Action& a : plan) {
    if (!s.empty()) s += ' ';
    s += a.Name();
  }
  return s;
}

// Expected skeleton per task at reset (the first plan of the BFS; objects in TaskInfo order).
TEST(TampDomain, EveryRobosuiteProblemGetsItsSkeleton) {
  const std::map<std::string, std::string> expected = {
      {"RS-Lift", "pick(cube)"},
      {"RS-Bread", "pick(bread) place(bread,compartment1)"},
      {"RS-Can", "pick(can) place(can,compartment3)"},
      {"RS-Milk", "pick(milk) place(milk,compartment0)"},
      {"RS-Cereal", "pick(cereal) place(cereal,compartment2)"},
      {"RS-NutRound", "pick(round_nut) place(round_nut,silver_peg)"},
      {"RS-NutSquare", "pick(square_nut) place(square_nut,gold_peg)"},
      {"RS-CanBread", "pick(bread) place(bread,compartment0) pick(can) place(can,compartment1)"},
      {"RS-CerealMilk", "pick(milk) place(milk,compartment0) pick(cereal) place(cereal,compartment1)"},
      {"RS-NutAssembly", "pick(square_nut) place(square_nut,gold_peg) pick(round_nut) place(round_nut,silver_peg)"},
  };
  for (const auto& [task, skeleton] : expected) {
    SCOPED_TRACE(task);
    const auto env = envs::MakeEnv(task);
    env->Reset(1);
    const methods::tamp::Problem p = methods::tamp::TaskProblem(env->task(), env->GetState());
    const auto plans = FindPlans(p, 8);
    ASSERT_FALSE(plans.empty());
    EXPECT_EQ(Names(plans.front()), skeleton);
    for (const auto& plan : plans) EXPECT_EQ(plan.size(), plans.front().size());  // all shortest
  }
}

TEST(TampDomain, TwoObjectTasksAlsoOfferTheOtherOrder) {
  const auto env = envs::MakeEnv("RS-CanBread");
  env->Reset(2);
  const auto plans = FindPlans(methods::tamp::TaskProblem(env->task(), env->GetState()), 8);
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(Names(plans[1]), "pick(can) place(can,compartment1) pick(bread) place(bread,compartment0)");
}

TEST(TampDomain, UnreachableGoalHasNoPlan) {
  methods::tamp::Objects o;
  o.graspable = {"can"};
  o.compartments = {"compartment0"};
  o.pegs = {"gold_peg"};
  o.fits = {{"can", "compartment0"}};
  const auto p = methods::tamp::MakeProblem("unreachable", o, {"HandEmpty"}, {"On(can,gold_peg)"});
  EXPECT_TRUE(FindPlans(p).empty());
  // Reachable once the fact is allowed.
  o.fits.push_back({"can", "gold_peg"});
  const auto q = methods::tamp::MakeProblem("reachable", o, {"HandEmpty"}, {"On(can,gold_peg)"});
  ASSERT_EQ(FindPlans(q).size(), 1u);
  EXPECT_EQ(Names(FindPlans(q).front()), "pick(can) place(can,gold_peg)");
}

TEST(TampDomain, NoPlanWhileTheHandIsNotEmptyAndNothingIsHeld) {
  methods::tamp::Objects o;
  o.graspable = {"can"};
  o.compartments = {"compartment0"};
  o.fits = {{"can", "compartment0"}};
  EXPECT_TRUE(FindPlans(methods::tamp::MakeProblem("no hand", o, {}, {"In(can,compartment0)"})).empty());
}

TEST(TampDomain, DoorNeedsTurnBeforeOpenAndPushMovesAnObject) {
  methods::tamp::Objects o;
  o.doors = {"door"};
  o.pushable = {"puck"};
  o.compartments = {"compartment0", "compartment1"};
  o.fits = {{"puck", "compartment1"}};
  const auto p = methods::tamp::MakeProblem("door", o, {"HandEmpty", "In(puck,compartment0)"},
                                           {"DoorOpen(door)", "In(puck,compartment1)"});
  const auto plans = FindPlans(p, 8);
  ASSERT_FALSE(plans.empty());
  for (const auto& plan : plans) {
    ASSERT_EQ(plan.size(), 3u);
    int turn = -1, open = -1;
    for (size_t i = 0; i < plan.size(); ++i) {
      if (plan[i].kind == OpKind::kTurn) turn = static_cast<int>(i);
      if (plan[i].kind == OpKind::kOpen) open = static_cast<int>(i);
    }
    EXPECT_LT(turn, open) << Names(plan);
  }
}

TEST(TampDomain, FitsNamingAnUnknownRegionIsAnError) {
  methods::tamp::Objects o;
  o.graspable = {"can"};
  o.fits = {{"can", "bin9"}};
  try {
    methods::tamp::MakeProblem("bad", o, {}, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bin9"), std::string::npos);
  }
  EXPECT_THROW(methods::tamp::TaskProblem(envs::MakeEnv("RS-Door")->task(), {}), std::invalid_argument);
}

TEST(TampSamplers, PlacementsLieInsideTheirRegion) {
  for (const std::string task : {"RS-Can", "RS-Cereal", "RS-NutRound", "RS-NutSquare"}) {
    SCOPED_TRACE(task);
    const auto env = envs::MakeEnv(task);
    env->Reset(4);
    methods::tamp::TampPlanner planner(*env, {}, 4);
    const auto goal = methods::tamp::TaskProblem(env->task(), env->GetState()).goal;
    const int object = 0;
    int region = -1;
    for (size_t r = 0; r < env->task().regions.size(); ++r)
      for (const auto& atom : goal)
        if (atom.find("," + env->task().regions[r].name + ")") != std::string::npos) region = static_cast<int>(r);
    ASSERT_GE(region, 0);
    const auto grasps = planner.SampleGrasps(env->data(), object, 6);
    ASSERT_FALSE(grasps.empty());
    const Eigen::Vector3d obj = env->GetState().objects[object].pos_w;
    for (const auto& g : grasps) EXPECT_LT((g.hand_pos - obj).head<2>().norm(), 0.08);  // at the object (nut: handle)
    const auto places = planner.SamplePlacements(grasps.front(), object, region, 10);
    ASSERT_EQ(places.size(), 10u);
    for (const auto& p : places) {
      envs::State s = env->GetState();
      s.objects[object].pos_w = p.rest_pos;
      EXPECT_TRUE(methods::tamp::InRegion(env->task(), s, object, region)) << p.rest_pos.transpose();
      EXPECT_EQ(p.rest_pos.head<2>(), p.obj_pos.head<2>());
      EXPECT_LE(p.rest_pos.z(), p.obj_pos.z());
      // The hand keeps its grasp: object-to-hand offset turned with the object.
      EXPECT_NEAR((p.hand_pos - p.obj_pos).norm(), (grasps.front().hand_pos - grasps.front().obj_pos).norm(), 1e-9);
      if (task == "RS-NutSquare") {  // squared with the peg
        const double yaw = methods::manipulation::AxisYaw(p.obj_quat, 0);
        EXPECT_NEAR(methods::manipulation::WrapAngle(yaw, M_PI / 2), 0.0, 1e-6);
      }
    }
  }
}

TEST(TampParams, EveryFieldIsDeclaredOnceAndThePlannerIsAnEnum) {
  test_params::ExpectDeclaredOnce(methods::tamp::TampParamTable(), methods::TampMethod().params);
  harness::ParamSet p = test_params::Defaults(methods::TampMethod().params);
  EXPECT_EQ(methods::tamp::TampParamTable().Read(p).planner, planning::Planner::kRrtConnect);
  p.Set("tamp.planner", std::string("aitstar"));
  p.Set("tamp.skeletons", int64_t{2});
  const methods::tamp::TampConfig c = methods::tamp::TampParamTable().Read(p);
  EXPECT_EQ(c.planner, planning::Planner::kAitStar);
  EXPECT_EQ(c.skeletons, 2);
  p.Set("tamp.planner", std::string("prm"));
  EXPECT_THROW(methods::tamp::TampParamTable().Read(p), std::invalid_argument);
}

TEST(TampEpisode, CanSeedZeroSucceeds) {
  const auto env = envs::MakeEnv("RS-Can");
  const methods::MethodInfo info = methods::TampMethod();
  std::map<std::string, harness::ParamValue> values;
  for (const auto& spec : info.params) values[spec.name] = spec.default_value;
  const auto config = methods::tamp::TampParamTable().Read(harness::ParamSet(values));
  const methods::tamp::TampEpisode ep = methods::tamp::RunTampEpisode(*env, 0, config);
  EXPECT_TRUE(ep.outcome.success) << "failure: " << ep.failure << " after " << ep.outcome.length << " steps: " << ep.trace;
  EXPECT_EQ(ep.skeleton, "pick(can) place(can,compartment3)");
  EXPECT_GT(ep.plan_time_s, 0.0);
}

TEST(TampMethod, TinyBudgetCellRecordsACurvePointAndFailures) {
  const methods::MethodInfo info = methods::TampMethod();
  std::map<std::string, harness::ParamValue> values;
  for (const auto& spec : info.params) values[spec.name] = spec.default_value;
  values["tamp.plan_budget_s"] = 0.01;
  methods::CellContext ctx;
  ctx.task = "RS-Can";
  ctx.seed = 0;
  ctx.params = harness::ParamSet(values);
  ctx.budget.name = "test";
  ctx.budget.eval_episodes = 2;
  ctx.budget.eval_every = 1;
  ctx.make_env = envs::MakeEnvFactory("RS-Can");
  MemRecorder rec;
  info.make()->Run(ctx, rec);
  ASSERT_EQ(rec.curve.size(), 1u);
  EXPECT_EQ(rec.curve[0].n_eval, 2);
  EXPECT_EQ(rec.curve[0].success_rate, 0.0);
  int failures = 0;
  for (const auto& [key, steps] : rec.metrics)
    if (key.rfind("fail.", 0) == 0) failures += static_cast<int>(steps.size());
  EXPECT_EQ(failures, 2);  // one reason per failed episode
  EXPECT_EQ(rec.metrics["tamp.plan_time_s"].size(), 2u);
}

}  // namespace

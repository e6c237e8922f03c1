// The scripted primitives on the real RS-Can scene with oracle poses, and whole saycan cells.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "methods/llm/prompt_library.h"
#include "methods/method.h"
#include "methods/seq/sequencer.h"
#include "methods/saycan/saycan_skills.h"
#include "tests/harness/param_table_checks.h"
#include "tests/rl/memory_recorder.h"

namespace methods::saycan {
namespace {

using methods::rl::testing::MemoryRecorder;
using methods::rl::testing::ScratchDir;

seq::SeqConfig OracleTeleport() {
  seq::SeqConfig c;
  c.pose = seq::PoseSource::kOracle;
  c.motion_plan = false;  // straight to the IK goal: the grasp, not the planner, is under test
  c.stage_timeout = 1000;
  return c;
}

TEST(SayCanSkills, EveryParameterIsDeclaredOnce) {
  test_params::ExpectDeclaredOnce(SkillParamTable(), test_params::WithPrefix(FindMethod("saycan")->params, "saycan."));
  harness::ParamSet p = test_params::Defaults(SkillParamTable().Specs());
  p.Set("saycan.stall_steps", int64_t{7});
  p.Set("saycan.lift_m", 0.2);
  const SkillConfig c = SkillParamTable().Read(p);
  EXPECT_EQ(c.stall_steps, 7);
  EXPECT_EQ(c.lift_m, 0.2);
  EXPECT_EQ(c.pick_speed, SkillConfig{}.pick_speed);
}

TEST(SayCanSkills, SeqParametersAreTheSequencingModulesTable) {
  test_params::ExpectDeclaredOnce(seq::SeqParamTable(), test_params::WithPrefix(FindMethod("saycan")->params, "seq."));
}

TEST(SayCanSkills, PickGraspsAndLiftsTheCanWithOraclePoses) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv("RS-Can");
  const std::vector<seq::SeqStep> plan = seq::GroundPlanExact(env->task());
  const int can = plan[0].object;
  ASSERT_EQ(env->task().objects[can].name, "can");
  const SkillConfig config;
  int grasped = 0;
  for (uint64_t seed : {11u, 12u, 13u, 14u}) {
    seq::Sequencer seq(env.get(), plan, OracleTeleport());
    envs::Obs obs = seq.Reset(seed);
    const ContactProbe probe(*env);
    Primitive pick(Primitive::Kind::kPick, can, obs, config);
    const double can_z0 = env->GetState().objects.at(can).pos_w.z();
    for (int t = 0; t < 60 && seq.stage() == 0 && pick.phase() != Primitive::Phase::kDone; ++t)
      obs = seq.Step(pick.Act(*env, obs, probe)).obs;
    // The grasp stage's own condition (caged and risen 1 cm) moved the Sequencer on, holding the can.
    if (seq.stage() == 1 && env->IsGrasped(can) && env->GetState().objects.at(can).pos_w.z() > can_z0 + 0.01) ++grasped;
    EXPECT_FALSE(pick.descent_end().empty()) << "seed " << seed;
  }
  EXPECT_GE(grasped, 3) << "of 4 seeds";
}

// The top-grasped milk box hangs ~10 cm below the hand: the Sequencer raises the fixed bin pre-pose (at bin centre
// + 7.5 cm the box's carried points meet the bin, so IK found no collision-free goal) and the place succeeds.
TEST(SayCanSkills, TallBoxHeldByItsTopIsPlacedFromARaisedPrePose) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv("RS-Milk");
  const std::vector<seq::SeqStep> plan = seq::GroundPlanExact(env->task());
  seq::SeqConfig config;
  config.pose = seq::PoseSource::kOracle;
  config.collision = seq::Collision::kPointcloud;  // the default: the box's points ride with the hand into the IK goal check
  int raised = 0, placed = 0, ik_failures = 0;
  for (uint64_t seed : {21u, 22u, 23u}) {
    seq::Sequencer seq(env.get(), plan, config);
    const SayCanEpisode episode = RunSayCanEpisode(seq, seed, SkillConfig{});
    raised += episode.seq_metrics.count("seq.stage1.target_raise_m") ? 1 : 0;
    placed += episode.outcome.success ? 1 : 0;
    EXPECT_NE(episode.failure, "ik") << "seed " << seed;
    ik_failures += static_cast<int>(episode.seq_metrics.at("seq.ik_failures"));
  }
  EXPECT_GE(raised, 1) << "of 3 seeds";
  EXPECT_EQ(ik_failures, 0);
  EXPECT_GE(placed, 2) << "of 3 seeds";
}

TEST(SayCanSkills, ContactProbeSeesTheHandOnlyWhenItTouches) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv("RS-Can");
  env->Reset(5);
  for (int t = 0; t < 3; ++t) env->Step(Eigen::VectorXd::Zero(env->task().action_dim));  // contacts of a settled step
  const ContactProbe probe(*env);
  const auto& can = env->task().objects[seq::GroundPlanExact(env->task())[0].object];
  EXPECT_FALSE(probe.HandTouches(*env, can.geom_ids));  // the hand starts far above
  EXPECT_TRUE(probe.TouchesSurface(*env, can.geom_ids));  // the can rests on the bin floor
}

// A saycan cell of `task` with every declared default and `overrides`.
CellContext Cell(const std::string& task, int64_t episodes, const std::map<std::string, harness::ParamValue>& overrides) {
  const MethodInfo* info = FindMethod("saycan");
  EXPECT_NE(info, nullptr);
  CellContext ctx;
  ctx.task = task;
  ctx.seed = 1;
  for (const auto& p : info->params) ctx.params.Set(p.name, p.default_value);
  for (const auto& [k, v] : overrides) ctx.params.Set(k, v);
  ctx.budget.name = "test";
  ctx.budget.eval_episodes = episodes;
  ctx.make_env = envs::MakeEnvFactory(task);
  return ctx;
}

// Every failed eval episode has exactly one fail.* metric at its index; successes have none.
void ExpectOneFailurePerFailedEpisode(const MemoryRecorder& rec, int64_t episodes) {
  const auto evals = rec.Phase("eval");
  ASSERT_EQ(static_cast<int64_t>(evals.size()), episodes);
  for (const auto& e : evals) {
    int reasons = 0;
    for (const auto& [key, steps] : rec.metrics)
      if (key.rfind("fail.", 0) == 0 && steps.count(e.index)) ++reasons;
    EXPECT_EQ(reasons, e.success ? 0 : 1) << "eval episode " << e.index;
  }
}

TEST(SayCanMethod, CanCellRecordsACurvePointAndOneReasonPerFailedEpisode) {
  MemoryRecorder rec(ScratchDir("saycan_can"));
  const CellContext ctx = Cell("RS-Can", 4, {});
  FindMethod("saycan")->make()->Run(ctx, rec);
  ASSERT_EQ(rec.curve.size(), 1u);
  EXPECT_EQ(rec.curve[0].n_eval, 4);
  EXPECT_EQ(rec.metrics.at("saycan.plan_grounded").at(0), 1.0);
  EXPECT_TRUE(rec.metrics.count("seq.ik_failures"));
  ExpectOneFailurePerFailedEpisode(rec, 4);
}

TEST(SayCanMethod, AnUngroundablePlanFailsEveryEpisodeWithGrounding) {
  // A store whose RS-Can answer names a gold nut, which RS-Can does not have.
  const std::string dir = ScratchDir("saycan_store");
  const std::unique_ptr<envs::Env> env = envs::MakeEnv("RS-Can");
  const llm::PromptLibrary library(llm::DefaultPromptsDir());
  const nlohmann::json entry = {{"model", "gpt-4"}, {"temperature", 0.0}, {"system", "You are a helpful assistant."},
                                {"prompt", library.SayCanPrompt("robosuite", env->task().description)},
                                {"response", "1. pick gold nut\n2. put gold nut on/in gold peg"},
                                {"source", "test: an answer that grounds to nothing"}};
  std::filesystem::create_directories(std::filesystem::path(dir) / "gpt-4");
  std::ofstream(std::filesystem::path(dir) / "gpt-4" / "can.json") << entry.dump(2);
  MemoryRecorder rec(ScratchDir("saycan_grounding"));
  FindMethod("saycan")->make()->Run(Cell("RS-Can", 3, {{"llm.store", dir}}), rec);
  ASSERT_EQ(rec.curve.size(), 1u);
  EXPECT_EQ(rec.curve[0].success_rate, 0.0);
  ASSERT_TRUE(rec.metrics.count("fail.grounding"));
  EXPECT_EQ(rec.metrics.at("fail.grounding").size(), 3u);
  ExpectOneFailurePerFailedEpisode(rec, 3);
}

TEST(SayCanMethod, NoRecordedAnswerFailsEveryEpisodeWithNoPlan) {
  MemoryRecorder rec(ScratchDir("saycan_noplan"));
  FindMethod("saycan")->make()->Run(Cell("RS-Can", 2, {{"llm.store", ScratchDir("saycan_empty_store")}}), rec);
  ASSERT_EQ(rec.curve.size(), 1u);
  ASSERT_TRUE(rec.metrics.count("fail.no_plan"));
  EXPECT_EQ(rec.metrics.at("fail.no_plan").size(), 2u);
  ExpectOneFailurePerFailedEpisode(rec, 2);
}

}  // namespace
}  // namespace methods::saycan

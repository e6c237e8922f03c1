// The SayCan plan: recorded answers for every robosuite task, parsed against the skill library and grounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "envs/registry.h"
#include "methods/llm/llm_config.h"
#include "methods/llm/prompt_library.h"
#include "methods/plan/make.h"
#include "methods/method.h"
#include "methods/plan/skills.h"
#include "methods/saycan/saycan_plan.h"

namespace methods::saycan {
namespace {

harness::ParamSet Defaults() {
  harness::ParamSet params;
  for (const auto& p : FindMethod("saycan")->params) params.Set(p.name, p.default_value);
  return params;
}

using StepKey = std::tuple<int, int, int>;  // condition, object, region
std::vector<StepKey> Sorted(const std::vector<seq::SeqStep>& steps) {
  std::vector<StepKey> out;
  for (const auto& s : steps) out.emplace_back(static_cast<int>(s.condition), s.object, s.region);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SayCanPlan, EveryRobosuiteTaskHasARecordedSkillPlan) {
  const harness::ParamSet params = Defaults();
  int robosuite = 0;
  for (const std::string& name : envs::TaskNames()) {
    const std::unique_ptr<envs::Env> env = envs::MakeEnv(name);
    if (env->task().suite != "robosuite") continue;
    ++robosuite;
    const auto backend = llm::MakeBackend(llm::LlmConfigFromParams(params));
    const plan::SkillPlanResult result = plan::MakeSkillPlan(env->task(), plan::PlanConfigFromParams(params), *backend);
    ASSERT_TRUE(result) << name << ": " << result.error;
    EXPECT_TRUE(result.plan.dropped.empty()) << name;
    EXPECT_FALSE(result.plan.calls.empty()) << name;
  }
  EXPECT_GE(robosuite, 11);
}

TEST(SayCanPlan, PickPlaceTasksGroundToThePapersStages) {
  const harness::ParamSet params = Defaults();
  for (const std::string& name : envs::TaskNames()) {
    const std::unique_ptr<envs::Env> env = envs::MakeEnv(name);
    const envs::TaskInfo& task = env->task();
    if (task.suite != "robosuite" || name == "RS-Door") continue;
    const SayCanPlan plan = MakeSayCanPlan(task, params);
    ASSERT_TRUE(plan) << name << ": " << plan.error;
    EXPECT_EQ(plan.metrics.at("saycan.plan_grounded"), 1.0);
    // Same stages as App. G's PSL plan (CerealMilk's answer follows the description's order: compare as sets).
    EXPECT_EQ(Sorted(plan.steps), Sorted(seq::GroundPlanExact(task))) << name;
    // Each put follows a pick.
    for (size_t k = 0; k < plan.steps.size(); ++k)
      EXPECT_EQ(plan.steps[k].condition, k % 2 == 0 ? seq::Condition::kGrasp : seq::Condition::kPlace) << name;
  }
}

TEST(SayCanPlan, DoorSkillsHaveNoPrimitiveAndFailAsGrounding) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv("RS-Door");
  const SayCanPlan plan = MakeSayCanPlan(env->task(), Defaults());
  EXPECT_FALSE(plan);
  EXPECT_EQ(plan.failure, PlanFailure::kGrounding);
  EXPECT_NE(plan.error.find("grasp door handle"), std::string::npos) << plan.error;
  EXPECT_EQ(plan.metrics.at("saycan.plan_ok"), 1.0);  // the LLM's plan itself was fine
  EXPECT_EQ(plan.metrics.at("saycan.plan_grounded"), 0.0);
}

TEST(SayCanPlan, LabelsThatMatchNothingFailAsGrounding) {
  const std::unique_ptr<envs::Env> env = envs::MakeEnv("RS-Can");
  const llm::PromptLibrary library(llm::DefaultPromptsDir());
  const std::vector<std::string>& skills = library.SkillLibrary("robosuite");
  // A gold nut is not in RS-Can's scene.
  const plan::SkillPlan nut = plan::ParseSkillPlan("1. pick gold nut\n2. put gold nut on/in bin 1", skills);
  ASSERT_EQ(nut.calls.size(), 2u);
  const SayCanPlan a = GroundSkillCalls(env->task(), nut.calls, library.synonyms());
  EXPECT_EQ(a.failure, PlanFailure::kGrounding);
  EXPECT_TRUE(a.steps.empty());
  // A put onto something that is not a region.
  const plan::SkillPlan onto_can = plan::ParseSkillPlan("1. pick can\n2. put can on/in can", skills);
  const SayCanPlan b = GroundSkillCalls(env->task(), onto_can.calls, library.synonyms());
  EXPECT_EQ(b.failure, PlanFailure::kGrounding);
  // The recorded answer grounds: pick can (object), put on bin 1 (region).
  const plan::SkillPlan good = plan::ParseSkillPlan("1. pick can\n2. put can on/in bin 1", skills);
  const SayCanPlan c = GroundSkillCalls(env->task(), good.calls, library.synonyms());
  ASSERT_TRUE(c) << c.error;
  EXPECT_EQ(env->task().objects[c.steps[0].object].name, "can");
  EXPECT_EQ(env->task().regions[c.steps[1].region].labels.front(), "bin 1");
}

}  // namespace
}  // namespace methods::saycan

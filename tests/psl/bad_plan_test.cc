// The bad-plans ablation (psl.plan = swap_stages | wrong_object | drop_stage): what each corruption makes of the
// recorded plans of Meta-World and robosuite tasks, that the default (llm) and task plans are left as they were, that
// every wrong plan still runs in the Sequencer, and the plans a corruption cannot apply to.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "envs/registry.h"
#include "methods/llm/llm_config.h"
#include "methods/plan/make.h"
#include "methods/psl/learn_bad_plan.h"
#include "methods/psl/learn_plan.h"
#include "methods/seq/config.h"
#include "tests/psl/plan_fixtures.h"

namespace methods::psl {
namespace {

using testing::PslDefaults;
using testing::Task;

std::string Planned(const std::string& task_name, PlanChoice choice) {
  const envs::TaskInfo task = Task(task_name);
  const LearnPlan plan = ResolvePlan(task, choice, PslDefaults(choice));
  EXPECT_TRUE(plan.ok()) << plan.error;
  return DescribePlan(task, plan.steps);
}

TEST(BadPlans, MetaWorldAssemblyRecordedPlan) {
  EXPECT_EQ(Planned("MW-Assembly", PlanChoice::kLlm), "grasp 'green wrench' (wrench), place 'maroon peg' (peg region)");
  EXPECT_EQ(Planned("MW-Assembly", PlanChoice::kSwapStages),
            "place 'maroon peg' (peg region), grasp 'green wrench' (wrench)");
  // The wrench is the only movable object: the grasp goes to the peg, the first other object.
  EXPECT_EQ(Planned("MW-Assembly", PlanChoice::kWrongObject), "grasp 'maroon peg' (peg), place 'maroon peg' (peg region)");
  EXPECT_EQ(Planned("MW-Assembly", PlanChoice::kDropStage), "place 'maroon peg' (peg region)");
  // A place that no grasp precedes has nothing to place: it aims at no object (the correct plan's place keeps the
  // peg, the region's object).
  const envs::TaskInfo task = Task("MW-Assembly");
  EXPECT_EQ(ResolvePlan(task, PlanChoice::kLlm, PslDefaults()).steps[1].object, 1);
  EXPECT_EQ(ResolvePlan(task, PlanChoice::kSwapStages, PslDefaults()).steps[0].object, -1);
  EXPECT_EQ(ResolvePlan(task, PlanChoice::kDropStage, PslDefaults()).steps[0].object, -1);
  EXPECT_EQ(ResolvePlan(task, PlanChoice::kWrongObject, PslDefaults()).steps[1].object, 1);
}

TEST(BadPlans, MetaWorldBinPickAndHammerRecordedPlans) {
  EXPECT_EQ(Planned("MW-BinPick", PlanChoice::kLlm),
            "grasp 'cube in red bin' (cube), place 'blue bin' (blue_bin region)");
  EXPECT_EQ(Planned("MW-BinPick", PlanChoice::kWrongObject),
            "grasp 'red bin' (red_bin), place 'blue bin' (blue_bin region)");
  EXPECT_EQ(Planned("MW-BinPick", PlanChoice::kDropStage), "place 'blue bin' (blue_bin region)");
  EXPECT_EQ(Planned("MW-Hammer", PlanChoice::kLlm), "grasp 'red hammer' (hammer), push 'nail' (nail region)");
  EXPECT_EQ(Planned("MW-Hammer", PlanChoice::kSwapStages), "push 'nail' (nail region), grasp 'red hammer' (hammer)");
  EXPECT_EQ(Planned("MW-Hammer", PlanChoice::kWrongObject), "grasp 'nail' (nail), push 'nail' (nail region)");
  EXPECT_EQ(Planned("MW-Hammer", PlanChoice::kDropStage), "push 'nail' (nail region)");
}

TEST(BadPlans, RobosuiteRecordedPlans) {
  // robosuite's bin 1 is the fourth compartment in TaskInfo order.
  EXPECT_EQ(Planned("RS-Can", PlanChoice::kLlm), "grasp 'can' (can), place 'bin 1' (compartment3 region)");
  EXPECT_EQ(Planned("RS-Can", PlanChoice::kSwapStages), "place 'bin 1' (compartment3 region), grasp 'can' (can)");
  // No other movable object: the first other object, the first compartment (bin 2).
  EXPECT_EQ(Planned("RS-Can", PlanChoice::kWrongObject),
            "grasp 'bin 2' (compartment0), place 'bin 1' (compartment3 region)");
  EXPECT_EQ(Planned("RS-Can", PlanChoice::kDropStage), "place 'bin 1' (compartment3 region)");
  // Four stages: only the first two trade places, only the first grasp changes object (to the other nut, the first
  // other movable object), only the first stage goes.
  const envs::TaskInfo nuts = Task("RS-NutAssembly");
  const std::vector<seq::SeqStep> base = ResolvePlan(nuts, PlanChoice::kLlm, PslDefaults()).steps;
  ASSERT_EQ(base.size(), 4u);
  const std::vector<seq::SeqStep> swapped = ResolvePlan(nuts, PlanChoice::kSwapStages, PslDefaults()).steps;
  ASSERT_EQ(swapped.size(), 4u);
  EXPECT_EQ(swapped[0].label, base[1].label);
  EXPECT_EQ(swapped[1].label, base[0].label);
  EXPECT_EQ(swapped[3].label, base[3].label);
  const std::vector<seq::SeqStep> wrong = ResolvePlan(nuts, PlanChoice::kWrongObject, PslDefaults()).steps;
  ASSERT_EQ(wrong.size(), 4u);
  EXPECT_EQ(wrong[0].object, base[2].object) << DescribePlan(nuts, wrong);  // the gold nut instead of the silver
  EXPECT_TRUE(nuts.objects[wrong[0].object].movable);
  EXPECT_EQ(DescribePlan(nuts, {wrong.begin() + 1, wrong.end()}), DescribePlan(nuts, {base.begin() + 1, base.end()}));
  const std::vector<seq::SeqStep> dropped = ResolvePlan(nuts, PlanChoice::kDropStage, PslDefaults()).steps;
  EXPECT_EQ(DescribePlan(nuts, dropped), DescribePlan(nuts, {base.begin() + 1, base.end()}));
}

// The default psl.plan (llm) and psl.plan=task follow the plan their source gives, unchanged, on every task.
TEST(BadPlans, CorrectPlansAreLeftAsTheyWere) {
  EXPECT_EQ(PslConfig{}.plan, PlanChoice::kLlm);
  for (const std::string& name : envs::TaskNames()) {
    const envs::TaskInfo task = Task(name);
    const harness::ParamSet params = PslDefaults();
    const std::unique_ptr<llm::Backend> backend = llm::MakeBackend(llm::LlmConfigFromParams(params));
    const plan::PlanResult module = plan::MakePlan(task, plan::PlanConfigFromParams(params), *backend);
    ASSERT_TRUE(module) << name << ": " << module.error;
    const LearnPlan llm = ResolvePlan(task, PlanChoice::kLlm, params);
    ASSERT_TRUE(llm.ok()) << llm.error;
    ASSERT_EQ(llm.steps.size(), module.grounded.size()) << name;
    for (size_t k = 0; k < llm.steps.size(); ++k) {
      EXPECT_EQ(llm.steps[k].label, module.grounded[k].step.region) << name << " stage " << k;
      EXPECT_EQ(seq::AsString(llm.steps[k].condition), module.grounded[k].step.condition) << name << " stage " << k;
      EXPECT_EQ(llm.steps[k].region, module.grounded[k].grounding.target.region_index) << name << " stage " << k;
    }
    EXPECT_EQ(llm.metrics.at("psl.plan_stages"), static_cast<double>(llm.steps.size()));
    EXPECT_EQ(llm.metrics.at("psl.plan_corrupted"), 0.0);
    const LearnPlan stored = ResolvePlan(task, PlanChoice::kTask, PslDefaults(PlanChoice::kTask));
    ASSERT_TRUE(stored.ok()) << stored.error;
    EXPECT_EQ(DescribePlan(task, stored.steps), DescribePlan(task, seq::GroundPlanExact(task))) << name;
  }
  const envs::TaskInfo can = Task("RS-Can");
  const std::vector<seq::SeqStep> plan = seq::GroundPlanExact(can);
  const CorruptedPlan none = CorruptPlan(can, plan, PlanCorruption::kNone);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(DescribePlan(can, none.steps), DescribePlan(can, plan));
}

// Every wrong plan of the Fig. C.4 tasks runs: the Sequencer resets into it and steps through its stages.
TEST(BadPlans, WrongPlansRunInTheSequencer) {
  seq::SeqConfig config;
  config.motion_plan = false;  // the grids' Meta-World setting: oracle poses, teleport, no motion planning
  for (const std::string& name : {"MW-Assembly", "MW-BinPick", "MW-Hammer"}) {
    for (PlanChoice choice : {PlanChoice::kSwapStages, PlanChoice::kWrongObject, PlanChoice::kDropStage}) {
      std::unique_ptr<envs::Env> env = envs::MakeEnv(name);
      const LearnPlan plan = ResolvePlan(env->task(), choice, PslDefaults(choice));
      ASSERT_TRUE(plan.ok()) << plan.error;
      EXPECT_EQ(plan.metrics.at("psl.plan_corrupted"), 1.0);
      EXPECT_EQ(plan.metrics.at("psl.plan_stages"), static_cast<double>(plan.steps.size()));
      config.stage_timeout = 3;  // every stage ends within the 10 steps below
      seq::Sequencer sequencer(env.get(), plan.steps, config);
      sequencer.Reset(7);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(env->task().action_dim);
      for (int i = 0; i < 10; ++i) sequencer.Step(zero);
      const std::string what = name + std::string(" ") + DescribePlan(env->task(), plan.steps);
      EXPECT_EQ(sequencer.stage(), sequencer.num_stages() - 1) << what;
      // Standing still meets no wrong first stage: a leading place has nothing to place (MW-Assembly's peg is inside
      // its own region, which must not count), and nothing was grasped or pushed.
      EXPECT_FALSE(sequencer.stats()[0].condition_met) << what;
      if (sequencer.num_stages() > 1) EXPECT_TRUE(sequencer.stats()[0].timed_out) << what;
    }
  }
}

TEST(BadPlans, PlansACorruptionCannotApplyToAreErrorsThatSayWhy) {
  const LearnPlan swap = ResolvePlan(Task("MW-Disassemble"), PlanChoice::kSwapStages, PslDefaults());
  EXPECT_NE(swap.error.find("psl.plan=swap_stages needs a plan of at least 2 stages; the plan of task MW-Disassemble "
                            "has 1 (grasp 'green wrench' (wrench))"), std::string::npos) << swap.error;
  EXPECT_EQ(swap.error_key, "psl.plan");
  const LearnPlan drop = ResolvePlan(Task("RS-Lift"), PlanChoice::kDropStage, PslDefaults());
  EXPECT_NE(drop.error.find("psl.plan=drop_stage needs a plan of at least 2 stages"), std::string::npos) << drop.error;
  const LearnPlan wrong = ResolvePlan(Task("RS-Lift"), PlanChoice::kWrongObject, PslDefaults());
  EXPECT_NE(wrong.error.find("psl.plan=wrong_object needs a second object in the scene; task RS-Lift has only cube"),
            std::string::npos) << wrong.error;
  EXPECT_THROW(PlanForLearning(Task("RS-Lift"), PlanChoice::kWrongObject, PslDefaults()), std::runtime_error);
  // A plan of place stages only has no object stage to retarget.
  const envs::TaskInfo can = Task("RS-Can");
  std::vector<seq::SeqStep> places = seq::GroundPlanExact(can);
  places.erase(places.begin());
  const CorruptedPlan none = CorruptPlan(can, places, PlanCorruption::kWrongObject);
  EXPECT_NE(none.error.find("needs a stage that aims at an object"), std::string::npos) << none.error;
}

TEST(BadPlans, UnknownPlanWordsAreRejectedWithTheKey) {
  harness::ParamSet p = PslDefaults();
  p.Set("psl.plan", std::string("swapped"));
  try {
    PslParamTable().Read(p);
    FAIL() << "psl.plan 'swapped' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "psl.plan 'swapped' is unknown; valid: llm, task, swap_stages, wrong_object, drop_stage");
  }
}

}  // namespace
}  // namespace methods::psl

// The real scenes: every robosuite task's TaskInfo (its own labels) and, once the registry lists tasks,
// every registered task, must get its recorded App. G plan fully grounded, nothing dropped.
#include <gtest/gtest.h>

#include "envs/registry.h"
#include "envs/robosuite/robosuite_tasks.h"
#include "methods/llm/prompt_library.h"
#include "methods/llm/recorded_backend.h"
#include "methods/llm/response_store.h"
#include "methods/plan/make.h"

namespace {

// The checks for one task's TaskInfo.
void ExpectRecordedPlanGroundsFully(const envs::TaskInfo& info) {
  SCOPED_TRACE(info.name);
  static const llm::PromptLibrary library;
  static const llm::ResponseStore store(llm::DefaultStoreDir());
  llm::RecordedBackend backend(&store);
  const llm::PaperTask* paper = library.FindTask(info.name);
  ASSERT_NE(paper, nullptr) << "App. G (prompts/tasks.yaml) does not list " << info.name;
  EXPECT_EQ(info.description, paper->description) << "the env's description differs from App. G, so the "
                                                     "recorded answer would not be found";
  const auto plan = methods::plan::MakePlan(info, methods::plan::PlanConfig(), backend);
  ASSERT_TRUE(plan) << plan.error;
  for (const auto& d : plan.dropped) ADD_FAILURE() << "dropped: " << d.detail;
  ASSERT_EQ(plan.steps.size(), paper->plan.size());
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    EXPECT_EQ(plan.steps[i].region, paper->plan[i].first);
    EXPECT_EQ(plan.steps[i].condition, paper->plan[i].second);
    ASSERT_EQ(plan.grounded[i].grounding.status, methods::plan::GroundStatus::kGrounded);
  }
  // The env's own plan field is App. G's too.
  ASSERT_EQ(info.plan.size(), plan.steps.size());
  for (size_t i = 0; i < info.plan.size(); ++i) {
    EXPECT_EQ(info.plan[i].region, plan.steps[i].region);
    EXPECT_EQ(info.plan[i].condition, plan.steps[i].condition);
  }
}

TEST(RobosuiteTasks, EveryRecordedPlanGroundsFullyToItsScene) {
  const auto names = envs::robosuite::RobosuiteTaskNames();
  EXPECT_EQ(names.size(), 11u);
  for (const auto& name : names) ExpectRecordedPlanGroundsFully(envs::robosuite::MakeRobosuiteTask(name)->Info());
}

TEST(RobosuiteTasks, GroundedTargetsAreTheRightObjectsAndCompartments) {
  const auto info = envs::robosuite::MakeRobosuiteTask("RS-CanBread")->Info();
  static const llm::ResponseStore store(llm::DefaultStoreDir());
  llm::RecordedBackend backend(&store);
  const auto plan = methods::plan::MakePlan(info, methods::plan::PlanConfig(), backend);
  ASSERT_TRUE(plan) << plan.error;
  ASSERT_EQ(plan.grounded.size(), 4u);
  const auto& g = plan.grounded;
  ASSERT_GE(g[0].grounding.target.object_index, 0);
  EXPECT_EQ(info.objects[g[0].grounding.target.object_index].name, "can");
  ASSERT_GE(g[1].grounding.target.region_index, 0);  // "bin 1" is a compartment region
  ASSERT_GE(g[2].grounding.target.object_index, 0);
  EXPECT_EQ(info.objects[g[2].grounding.target.object_index].name, "bread");
  ASSERT_GE(g[3].grounding.target.region_index, 0);
  EXPECT_NE(g[1].grounding.target.region_index, g[3].grounding.target.region_index);
}

TEST(RegisteredTasks, EveryRegisteredTaskWithARecordedAnswerGroundsFully) {
  const auto names = envs::TaskNames();
  if (names.empty()) GTEST_SKIP() << "no task is registered in envs/registry.cc yet";
  static const llm::PromptLibrary library;
  for (const auto& name : names) {
    if (library.FindTask(name) == nullptr) continue;  // e.g. a kitchen multi-stage task: App. G has no plan
    ExpectRecordedPlanGroundsFully(envs::MakeEnv(name)->task());
  }
}

}  // namespace

// Every App. G task: the prompt built from its description finds the recorded GPT-4 answer, and that answer
// parses to exactly the plan App. G reports.
#include <gtest/gtest.h>

#include "methods/llm/prompt_library.h"
#include "methods/llm/recorded_backend.h"
#include "methods/llm/response_store.h"
#include "methods/plan/make.h"
#include "methods/plan/parse.h"
#include "tests/llm/rs_fixtures.h"

namespace {

using methods::plan::ParsePlan;

llm::CompletionRequest PaperRequest(const llm::PromptLibrary& library, const llm::PaperTask& task) {
  llm::CompletionRequest request;
  request.model = "gpt-4";
  request.temperature = 0;
  request.system = methods::plan::PlanConfig().system;
  request.prompt = library.PslPrompt(task.description);
  return request;
}

TEST(PaperPlans, LibraryListsEveryAppendixGTask) {
  const llm::PromptLibrary library;
  EXPECT_EQ(library.tasks().size(), 23u);  // 11 robosuite + 4 Meta-World + 5 kitchen + 3 obstructed
  for (const char* name : {"RS-Can", "RS-NutAssembly", "MW-Hammer", "K-Burner", "OS-Push"}) {
    EXPECT_NE(library.FindTask(name), nullptr) << name;
  }
  EXPECT_EQ(library.FindTask("RS-PickPlaceCan"), library.FindTask("RS-Can"));
}

TEST(PaperPlans, NutAssemblyPromptIsThePapersWording) {
  const llm::PromptLibrary library;
  EXPECT_EQ(library.PslPrompt(library.FindTask("RS-NutAssembly")->description),
            "Stage termination conditions: (grasp, place, push, open, close, turn). Task description: The silver nut "
            "goes on the silver peg and the gold nut goes on the gold peg. Give me a simple plan to solve the task "
            "using only the stage termination conditions. Make sure the plan follows the formatting specified below "
            "and make sure to take into account object geometry. Formatting of output: a list in which each element "
            "looks like: (<object/region>, <operator>). Don't output anything else.");
}

TEST(PaperPlans, EveryRecordedAnswerParsesToTheAppendixGPlan) {
  const llm::PromptLibrary library;
  const llm::ResponseStore store(llm::DefaultStoreDir());
  llm::RecordedBackend backend(&store);
  int checked = 0;
  for (const auto& task : library.tasks()) {
    SCOPED_TRACE(task.name);
    const llm::Completion answer = backend.Complete(PaperRequest(library, task));
    ASSERT_TRUE(answer) << answer.error;
    const auto parsed = ParsePlan(answer.text);
    ASSERT_EQ(parsed.steps.size(), task.plan.size()) << answer.text;
    for (size_t i = 0; i < task.plan.size(); ++i) {
      EXPECT_EQ(parsed.steps[i].region, task.plan[i].first);
      EXPECT_EQ(parsed.steps[i].condition, task.plan[i].second);
      EXPECT_FALSE(parsed.steps[i].swapped);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 23);
}

TEST(PaperPlans, EveryRobosuitePlanGroundsFullyInItsFixtureScene) {
  const llm::PromptLibrary library;
  const llm::ResponseStore store(llm::DefaultStoreDir());
  llm::RecordedBackend backend(&store);
  for (const auto& paper : library.tasks()) {
    if (paper.suite != "robosuite") continue;
    SCOPED_TRACE(paper.name);
    envs::TaskInfo task = test_llm::RsScene(paper.name);
    task.description = paper.description;
    const auto result = methods::plan::MakePlan(task, methods::plan::PlanConfig(), backend);
    ASSERT_TRUE(result) << result.error;
    EXPECT_TRUE(result.dropped.empty());
    ASSERT_EQ(result.steps.size(), paper.plan.size());
    for (size_t i = 0; i < paper.plan.size(); ++i) {
      EXPECT_EQ(result.steps[i].region, paper.plan[i].first);
      EXPECT_EQ(result.steps[i].condition, paper.plan[i].second);
      EXPECT_EQ(result.grounded[i].grounding.status, methods::plan::GroundStatus::kGrounded);
    }
  }
}

TEST(PaperPlans, SayCanPromptListsTheSuitesSkillLibrary) {
  const llm::PromptLibrary library;
  const std::string prompt = library.SayCanPrompt("metaworld", "use the red hammer to push in the nail.");
  EXPECT_EQ(prompt,
            "Given the following library of robot skills: grasp cube, place cube on/in X, grasp hammer, place hammer, "
            "hit nail with hammer, grasp wrench, lift wrench. Task description: use the red hammer to push in the "
            "nail. Give me a simple plan to solve the task using only the provided skill library. Make sure the plan "
            "follows the formatting specified below and make sure to take into account object geometry. Formatting "
            "of output: a list of robot skills. Don't output anything else.");
  EXPECT_EQ(library.SkillLibrary("robosuite").size(), 15u);
  EXPECT_EQ(library.SkillLibrary("kitchen").size(), 14u);
  EXPECT_EQ(library.SkillLibrary("obstructed").size(), 7u);
  EXPECT_THROW(library.SayCanPrompt("libero", "x"), std::logic_error);
}

}  // namespace

namespace {

TEST(FillTemplate, MissingPlaceholderIsAnErrorNamingIt) {
  EXPECT_EQ(llm::FillTemplate("a {x} b", {{"x", "1"}}), "a 1 b");
  try {
    llm::FillTemplate("no placeholder here", {{"description", "d"}});
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("{description}"), std::string::npos) << e.what();
  }
}

TEST(PromptLibrary, MissingFolderIsAnErrorNamingTheFile) {
  try {
    llm::PromptLibrary library("/nonexistent/prompts");
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/prompts/psl_prompt.txt"), std::string::npos) << e.what();
  }
}

}  // namespace

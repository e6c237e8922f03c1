// SayCan answers ("a list of robot skills") matched to the suite's skill library.
#include <gtest/gtest.h>

#include "methods/llm/prompt_library.h"
#include "methods/plan/parse.h"
#include "methods/plan/skills.h"

namespace {

using methods::plan::ParseSkillPlan;
using methods::plan::SkillDropReason;

const std::vector<std::string>& Robosuite() {
  static const llm::PromptLibrary library;
  return library.SkillLibrary("robosuite");
}

std::vector<std::pair<std::string, std::string>> Calls(const methods::plan::SkillPlan& plan) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& c : plan.calls) out.emplace_back(c.skill, c.argument);
  return out;
}

const std::vector<std::pair<std::string, std::string>> kCanIntoBin1 = {{"pick can", ""}, {"put can on/in X", "bin 1"}};

TEST(ParseItemList, ListsLinesAndCommaSeparatedItems) {
  using methods::plan::ParseItemList;
  EXPECT_EQ(ParseItemList(R"(["pick can", "put can in bin 1"])"),
            (std::vector<std::string>{"pick can", "put can in bin 1"}));
  EXPECT_EQ(ParseItemList("Plan:\n1. pick can\n2. put can in bin 1."),
            (std::vector<std::string>{"pick can", "put can in bin 1"}));
  EXPECT_EQ(ParseItemList("pick can, put can in bin 1"), (std::vector<std::string>{"pick can", "put can in bin 1"}));
  EXPECT_TRUE(ParseItemList("  ").empty());
}

TEST(ParseSkillPlan, JsonListOfLibrarySkillsBindsX) {
  const auto plan = ParseSkillPlan(R"(["pick can", "put can on/in bin 1"])", Robosuite());
  EXPECT_EQ(plan.status, methods::plan::ParseStatus::kOk);
  EXPECT_EQ(Calls(plan), kCanIntoBin1);
  EXPECT_TRUE(plan.dropped.empty());
}

TEST(ParseSkillPlan, NumberedLinesWithArticlesAndEitherPreposition) {
  const auto plan = ParseSkillPlan("1. Pick the can.\n2. Put the can into bin 1.", Robosuite());
  EXPECT_EQ(Calls(plan), kCanIntoBin1);
}

TEST(ParseSkillPlan, CurlyQuotesAndCodeFence) {
  const auto plan = ParseSkillPlan("```\n[\u201cpick can\u201d, \u201cput can on bin 1\u201d]\n```", Robosuite());
  EXPECT_EQ(Calls(plan), kCanIntoBin1);
}

TEST(ParseSkillPlan, SkillsOutsideTheLibraryAreDroppedWithAReason) {
  const auto plan = ParseSkillPlan(R"(["pick can", "fly to bin 1", "put can on/in", "put can in bin 1"])", Robosuite());
  EXPECT_EQ(Calls(plan), kCanIntoBin1);
  ASSERT_EQ(plan.dropped.size(), 2u);
  EXPECT_EQ(plan.dropped[0].reason, SkillDropReason::kNotInLibrary);
  EXPECT_EQ(plan.dropped[1].reason, SkillDropReason::kMissingArgument);
}

TEST(ParseSkillPlan, NothingFromTheLibraryIsNoSteps) {
  EXPECT_EQ(ParseSkillPlan("I cannot do that.", Robosuite()).status, methods::plan::ParseStatus::kNoSteps);
  EXPECT_EQ(ParseSkillPlan("", Robosuite()).status, methods::plan::ParseStatus::kEmptyAnswer);
}

TEST(ParseSkillPlan, DoorSkillsWithoutArguments) {
  const auto plan = ParseSkillPlan("- grasp door handle\n- turn door handle", Robosuite());
  ASSERT_EQ(plan.calls.size(), 2u);
  EXPECT_EQ(plan.calls[0].skill, "grasp door handle");
  EXPECT_EQ(plan.calls[1].skill, "turn door handle");
}

}  // namespace

namespace {

TEST(MakeSkillPlan, SendsTheSuitesSayCanPromptAndParsesTheAnswer) {
  envs::TaskInfo task;
  task.name = "RS-Can";
  task.suite = "robosuite";  // description left empty: App. G's is used
  llm::CompletionRequest seen;
  llm::FunctionBackend backend([&](const llm::CompletionRequest& r) {
    seen = r;
    llm::Completion c;
    c.text = "1. pick can\n2. put can in bin 1\n3. celebrate";
    return c;
  });
  const auto result = methods::plan::MakeSkillPlan(task, methods::plan::PlanConfig(), backend);
  ASSERT_TRUE(result) << result.error;
  EXPECT_EQ(seen.prompt.rfind("Given the following library of robot skills: pick can, pick milk,", 0), 0u) << seen.prompt;
  EXPECT_NE(seen.prompt.find("Task description: can goes into bin 1. Give me"), std::string::npos);
  EXPECT_EQ(Calls(result.plan), kCanIntoBin1);
  EXPECT_EQ(result.Metrics().at("saycan.plan_dropped"), 1);
}

TEST(MakeSkillPlan, AnswerWithNoLibrarySkillIsAnEmptyPlan) {
  envs::TaskInfo task;
  task.name = "RS-Lift";
  task.suite = "robosuite";
  llm::FunctionBackend backend([](const llm::CompletionRequest&) {
    llm::Completion c;
    c.text = "[\"lift red cube\"]";
    return c;
  });
  EXPECT_EQ(methods::plan::MakeSkillPlan(task, methods::plan::PlanConfig(), backend).status,
            methods::plan::PlanStatus::kEmptyPlan);
  task.suite = "unknown-suite";
  EXPECT_THROW(methods::plan::MakeSkillPlan(task, methods::plan::PlanConfig(), backend), std::logic_error);
}

}  // namespace

// The hallucination filter and the Plan pipeline: what is dropped, why, and when a plan is an error.
#include <gtest/gtest.h>

#include "methods/llm/prompt_library.h"
#include "methods/plan/filter.h"
#include "methods/llm/recorded_backend.h"
#include "methods/llm/response_store.h"
#include "methods/plan/make.h"
#include "tests/llm/rs_fixtures.h"

namespace {

using methods::plan::DropReason;
using methods::plan::PlanFromAnswer;
using methods::plan::PlanStatus;

const methods::plan::SynonymTable& Synonyms() {
  static const llm::PromptLibrary library;
  return library.synonyms();
}

methods::plan::PlanResult Plan(const envs::TaskInfo& task, const std::string& answer) {
  return PlanFromAnswer(task, answer, Synonyms());
}

std::vector<DropReason> Reasons(const methods::plan::PlanResult& r) {
  std::vector<DropReason> out;
  for (const auto& d : r.dropped) out.push_back(d.reason);
  return out;
}

TEST(HallucinationFilter, UnknownConditionIsDroppedAndTheRestKept) {
  const auto r = Plan(test_llm::PickPlaceScene("RS-Can"), R"([("can", "pick"), ("bin 1", "place")])");
  ASSERT_TRUE(r) << r.error;
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].region, "bin 1");
  EXPECT_EQ(Reasons(r), std::vector<DropReason>{DropReason::kUnknownCondition});
  EXPECT_NE(r.dropped[0].detail.find("'pick'"), std::string::npos);
}

TEST(HallucinationFilter, RegionsThatAreNotInTheSceneAreDropped) {
  const auto r = Plan(test_llm::PickPlaceScene("RS-Can"),
                      R"([("can", "grasp"), ("bin 5", "place"), ("blue plate", "place"), ("bin 1", "place")])");
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(Reasons(r), (std::vector<DropReason>{DropReason::kNoMatch, DropReason::kNoMatch}));
}

TEST(HallucinationFilter, AmbiguousRegionIsDroppedWithItsCandidates) {
  const auto r = Plan(test_llm::NutScene("RS-NutAssembly"), R"([("nut", "grasp"), ("gold peg", "place")])");
  ASSERT_TRUE(r) << r.error;
  EXPECT_EQ(Reasons(r), std::vector<DropReason>{DropReason::kAmbiguousRegion});
  EXPECT_NE(r.dropped[0].detail.find("square_nut"), std::string::npos) << r.dropped[0].detail;
  EXPECT_NE(r.dropped[0].detail.find("round_nut"), std::string::npos) << r.dropped[0].detail;
}

TEST(HallucinationFilter, InflectedConditionsAreKeptInCanonicalForm) {
  const auto r = Plan(test_llm::PickPlaceScene("RS-Can"), R"([("Can", "Grasped"), ("Bin 1", "placing")])");
  ASSERT_TRUE(r) << r.error;
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].condition, "grasp");
  EXPECT_EQ(r.steps[1].condition, "place");
  EXPECT_TRUE(r.dropped.empty());
}

TEST(HallucinationFilter, EveryStepHallucinatedIsAnEmptyPlanError) {
  const auto r = Plan(test_llm::PickPlaceScene("RS-Can"), R"([("spoon", "lift"), ("bin 9", "place")])");
  EXPECT_EQ(r.status, PlanStatus::kEmptyPlan);
  EXPECT_EQ(Reasons(r), (std::vector<DropReason>{DropReason::kUnknownCondition, DropReason::kNoMatch}));
  EXPECT_NE(r.error.find("unknown_condition"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("bin 9"), std::string::npos) << r.error;
}

TEST(HallucinationFilter, AnswerWithoutStepsIsANoStepsError) {
  const auto r = Plan(test_llm::LiftScene(), "I would lift the cube carefully.");
  EXPECT_EQ(r.status, PlanStatus::kNoSteps);
  EXPECT_NE(r.error.find("RS-Lift"), std::string::npos);
}

TEST(HallucinationFilter, VerbFirstLinesWithPronounsStillGround) {
  const auto r = Plan(test_llm::PickPlaceScene("RS-Can"), "Step 1: grasp the can\nStep 2: place it in bin 1");
  ASSERT_TRUE(r) << r.error;
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.grounded[1].grounding.target.region_index, 0);
}

TEST(PlanResult, MetricsCountStepsAndEveryDropReason) {
  const auto r = Plan(test_llm::PickPlaceScene("RS-Can"),
                      R"([("can", "grasp"), ("can", "pick"), ("bin", "place"), ("bin 7", "place"), ("bin 1", "place")])");
  const auto m = r.Metrics();
  EXPECT_EQ(m.at("plan.ok"), 1);
  EXPECT_EQ(m.at("plan.steps"), 2);
  EXPECT_EQ(m.at("plan.parsed_steps"), 5);
  EXPECT_EQ(m.at("plan.dropped"), 3);
  EXPECT_EQ(m.at("plan.dropped.unknown_condition"), 1);
  EXPECT_EQ(m.at("plan.dropped.ambiguous_region"), 1);
  EXPECT_EQ(m.at("plan.dropped.no_match"), 1);
  EXPECT_EQ(m.at("plan.dropped.empty_region"), 0);
}

TEST(MakePlan, UsesTheAppendixGDescriptionWhenTheTaskHasNone) {
  envs::TaskInfo task = test_llm::PickPlaceScene("RS-Milk");  // no description set
  llm::CompletionRequest seen;
  llm::FunctionBackend backend([&](const llm::CompletionRequest& r) {
    seen = r;
    llm::Completion c;
    c.text = R"([("milk", "grasp"), ("bin 2", "place")])";
    return c;
  });
  const auto r = methods::plan::MakePlan(task, methods::plan::PlanConfig(), backend);
  ASSERT_TRUE(r) << r.error;
  EXPECT_NE(seen.prompt.find("Task description: milk goes into bin 2. Give me"), std::string::npos) << seen.prompt;
  EXPECT_EQ(seen.model, "gpt-4");
  EXPECT_EQ(seen.temperature, 0.0);
}

TEST(MakePlan, BackendFailureIsAnLlmFailedStatusCarryingTheBackendsError) {
  envs::TaskInfo task = test_llm::LiftScene();
  task.description = "lift the red cube, gently.";  // not what App. G recorded
  llm::ResponseStore store(llm::DefaultStoreDir());
  llm::RecordedBackend backend(&store);
  const auto r = methods::plan::MakePlan(task, methods::plan::PlanConfig(), backend);
  EXPECT_EQ(r.status, PlanStatus::kLlmFailed);
  EXPECT_EQ(r.completion.status, llm::CompletionStatus::kNotRecorded);
  EXPECT_NE(r.error.find(llm::ResponseStore::Key({"gpt-4", 0, "You are a helpful assistant.", r.prompt, 0})),
            std::string::npos)
      << r.error;
}

TEST(MakePlan, TaskWithoutAnyDescriptionIsReported) {
  envs::TaskInfo task = test_llm::LiftScene();
  task.name = "RS-Unlisted";
  llm::FunctionBackend never([](const llm::CompletionRequest&) -> llm::Completion {
    ADD_FAILURE() << "the backend must not be called";
    return {};
  });
  EXPECT_EQ(methods::plan::MakePlan(task, methods::plan::PlanConfig(), never).status, PlanStatus::kNoDescription);
}

}  // namespace

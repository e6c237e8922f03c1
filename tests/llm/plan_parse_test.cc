// What LLMs actually emit, parsed (or rejected) as specified: one row per answer shape.
#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "methods/plan/parse.h"

namespace {

using methods::plan::ParsePlan;
using methods::plan::ParseStatus;
using Pairs = std::vector<std::pair<std::string, std::string>>;

struct Case {
  const char* name;
  std::string answer;
  ParseStatus status;
  Pairs steps;  // expected (region, condition), condition lower case as written
};

// gtest prints a case by its name.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

const Pairs kCanBin = {{"can", "grasp"}, {"bin 1", "place"}};

std::vector<Case> Cases() {
  return {
      {"StraightQuoteTuples", R"([("can", "grasp"), ("bin 1", "place")])", ParseStatus::kOk, kCanBin},
      {"CurlyDoubleQuoteTuples", "[(\u201ccan\u201d, \u201cgrasp\u201d), (\u201cbin 1\u201d, \u201cplace\u201d)]",
       ParseStatus::kOk, kCanBin},
      {"CurlySingleQuoteTuples", "[(\u2018can\u2019, \u2018grasp\u2019), (\u2018bin 1\u2019, \u2018place\u2019)]",
       ParseStatus::kOk, kCanBin},
      {"PythonSingleQuotes", R"([('can', 'grasp'), ('bin 1', 'place')])", ParseStatus::kOk, kCanBin},
      {"BracePairs", R"([{"can", "grasp"}, {"bin 1", "place"}])", ParseStatus::kOk, kCanBin},
      {"JsonArrays", R"([["can", "grasp"], ["bin 1", "place"]])", ParseStatus::kOk, kCanBin},
      {"JsonObjectsWithFieldNames",
       R"([{"object": "can", "condition": "grasp"}, {"region": "bin 1", "stage termination condition": "place"}])",
       ParseStatus::kOk, kCanBin},
      {"JsonObjectRegionToCondition", R"({"can": "grasp", "bin 1": "place"})", ParseStatus::kOk, kCanBin},
      {"JsonWrappedInAnObject", R"({"plan": [["can", "grasp"], ["bin 1", "place"]]})", ParseStatus::kOk, kCanBin},
      {"CodeFence", "```python\n[(\"can\", \"grasp\"), (\"bin 1\", \"place\")]\n```", ParseStatus::kOk, kCanBin},
      {"ProseAroundTheList",
       "Sure! Here's the plan:\n[(\"can\", \"grasp\"), (\"bin 1\", \"place\")]\nThis grasps the can (the red, "
       "cylindrical one) first, then places it.",
       ParseStatus::kOk, kCanBin},
      {"NumberedTupleLines", "1. (\"can\", \"grasp\")\n2. (\"bin 1\", \"place\")", ParseStatus::kOk, kCanBin},
      {"NumberedPlainLines", "1. can, grasp\n2. bin 1, place", ParseStatus::kOk, kCanBin},
      {"BulletedVerbFirstLines", "Plan:\n- Grasp the can\n- Place in bin 1", ParseStatus::kOk,
       {{"can", "grasp"}, {"bin 1", "place"}}},
      {"BulletedColonLines", "* can: grasp\n* bin 1: place", ParseStatus::kOk, kCanBin},
      {"MarkdownBoldDashLines", "1. **can** - grasp\n2. **bin 1** - place", ParseStatus::kOk, kCanBin},
      {"ArrowLines", "can -> grasp\nbin 1 \u2192 place", ParseStatus::kOk, kCanBin},
      {"UnquotedTuples", "[(can, grasp), (bin 1, place)]", ParseStatus::kOk, kCanBin},
      {"TuplesWithoutAnOuterList", R"(("can", "grasp"), ("bin 1", "place"))", ParseStatus::kOk, kCanBin},
      {"ConditionFirstIsSwapped", R"([("grasp", "can"), ("place", "bin 1")])", ParseStatus::kOk, kCanBin},
      {"CapitalizedAndInflected", R"([("Can", "Grasp"), ("Bin 1", "Placed")])", ParseStatus::kOk,
       {{"Can", "grasp"}, {"Bin 1", "placed"}}},
      {"FullWidthPunctuation", "[\uff08\"can\"\uff0c\"grasp\"\uff09]", ParseStatus::kOk, {{"can", "grasp"}}},
      {"TruncatedAnswerKeepsWhatItHas", R"([("can", "grasp"), ("bin 1", "pla)", ParseStatus::kOk,
       {{"can", "grasp"}, {"bin 1", "pla"}}},
      {"UnbalancedClosersAreIgnored", R"([("can", "grasp")), ("bin 1", "place")]])", ParseStatus::kOk, kCanBin},
      {"ApostropheInProseDoesNotOpenAQuote", "Here's the robot's plan: [('can', 'grasp')]", ParseStatus::kOk,
       {{"can", "grasp"}}},
      {"JsonFenceEchoingThePromptsFieldNames",
       "```json\n[\n  {\"object/region\": \"can\", \"stage termination condition\": \"grasp\"},\n"
       "  {\"object/region\": \"bin 1\", \"stage termination condition\": \"place\"}\n]\n```",
       ParseStatus::kOk, kCanBin},
      {"AngleBracketsEchoedFromTheFormat", "[(<can>, <grasp>), (<bin 1>, <place>)]", ParseStatus::kOk, kCanBin},
      {"TripleIsNotAPair", R"([("can", "grasp", "fast")])", ParseStatus::kNoSteps, {}},
      {"EmptyRegionIsNotAPair", R"([("", "grasp")])", ParseStatus::kNoSteps, {}},
      {"EmptyAnswer", " \n\t", ParseStatus::kEmptyAnswer, {}},
      {"Refusal", "I'm sorry, I cannot help with that request.", ParseStatus::kNoSteps, {}},
  };
}

class ParsePlanCase : public ::testing::TestWithParam<Case> {};

TEST_P(ParsePlanCase, ParsesAsSpecified) {
  const Case& c = GetParam();
  const auto plan = ParsePlan(c.answer);
  EXPECT_EQ(plan.status, c.status) << methods::plan::AsString(plan.status);
  Pairs got;
  for (const auto& s : plan.steps) got.emplace_back(s.region, s.condition);
  EXPECT_EQ(got, c.steps);
}

INSTANTIATE_TEST_SUITE_P(Answers, ParsePlanCase, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(ParsePlan, SwappedStepsAreMarked) {
  const auto plan = ParsePlan(R"([("grasp", "can"), ("bin 1", "place")])");
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_TRUE(plan.steps[0].swapped);
  EXPECT_FALSE(plan.steps[1].swapped);
}

TEST(ParsePlan, ProseGroupsOutsideTheListAreNotSteps) {
  // The parenthesis before the list holds two items, but only the list counts.
  const auto plan = ParsePlan("Using (grasp, place):\n[(\"can\", \"grasp\")]\n(bin 1, place) is not needed.");
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.steps[0].region, "can");
  EXPECT_EQ(plan.format, methods::plan::PlanFormat::kBracketed);
}

TEST(CanonicalCondition, AcceptsTheSixConditionsAndTheirInflectionsOnly) {
  using methods::plan::CanonicalCondition;
  EXPECT_EQ(CanonicalCondition("Grasp"), "grasp");
  EXPECT_EQ(CanonicalCondition("placed"), "place");
  EXPECT_EQ(CanonicalCondition("pushing"), "push");
  EXPECT_EQ(CanonicalCondition("opened"), "open");
  EXPECT_EQ(CanonicalCondition("closes"), "close");
  EXPECT_EQ(CanonicalCondition(" turn. "), "turn");
  EXPECT_FALSE(CanonicalCondition("pick"));
  EXPECT_FALSE(CanonicalCondition("lift"));
  EXPECT_FALSE(CanonicalCondition("grasp and place"));
  EXPECT_FALSE(CanonicalCondition(""));
}

}  // namespace

namespace {

// Random mixes of brackets, quotes, separators, bullets and words: the parser never throws or crashes, and
// every step it returns has a region and a condition.
TEST(ParsePlan, NeverThrowsOnRandomBracketSoup) {
  const std::vector<std::string> pieces = {"(", ")", "[", "]", "{", "}", "\"", "'", "\u201c", "\u201d", ",", ":",
                                           "\n", "1. ", "- ", "```", "can", "grasp", "bin 1", "place", " ", "->",
                                           "it's", "\u2019", "Step 2:", "\t", "*", "<", ">"};
  std::mt19937 rng(20240501);
  std::uniform_int_distribution<size_t> pick(0, pieces.size() - 1), length(0, 40);
  for (int i = 0; i < 3000; ++i) {
    std::string answer;
    for (size_t n = length(rng); n > 0; --n) answer += pieces[pick(rng)];
    methods::plan::ParsedPlan plan;
    ASSERT_NO_THROW(plan = ParsePlan(answer)) << answer;
    for (const auto& s : plan.steps) {
      EXPECT_FALSE(s.region.empty()) << answer;
      EXPECT_FALSE(s.condition.empty()) << answer;
    }
    ASSERT_NO_THROW(methods::plan::ParseItemList(answer)) << answer;
  }
}

}  // namespace

namespace {

TEST(ParsePlan, DeepNestingIsBoundedAndStillFindsTheSteps) {
  const std::string deep = std::string(100000, '[') + "(\"can\", \"grasp\")" + std::string(100000, ']');
  const auto plan = ParsePlan(deep);  // a recursion per bracket would overflow the stack here
  // Below the depth limit brackets are text, so at most the one pair survives, its region mangled.
  EXPECT_LE(plan.steps.size(), 1u);
  const auto shallow = ParsePlan("[[[[(\"can\", \"grasp\")]]]]");
  ASSERT_EQ(shallow.steps.size(), 1u);
  EXPECT_EQ(shallow.steps[0].region, "can");
}

}  // namespace

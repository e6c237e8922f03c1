// `--filter` parsing and matching.
#include <gtest/gtest.h>

#include "grid_fixture.h"
#include "harness/api/errors.h"

namespace grid_test {
namespace {

harness::Grid FilterGrid() {
  return Load(R"(
name: filt
budget: smoke
grid:
  method: [psl, e2e]
  task: [RS-Can, RS-Lift, K-MS-3]
  seed: [0, 1]
)");
}

size_t CountMatches(const std::string& filter_text) {
  harness::CellFilter filter = harness::ParseCellFilter(filter_text);
  size_t n = 0;
  for (const harness::Cell& c : FilterGrid().cells) n += harness::Matches(filter, c);
  return n;
}

TEST(CellFilter, ParsesTerms) {
  harness::CellFilter f = harness::ParseCellFilter("method=psl, task=RS-*");
  ASSERT_EQ(f.terms.size(), 2u);
  EXPECT_EQ(f.terms[0], (std::pair<std::string, std::string>{"method", "psl"}));
  EXPECT_EQ(f.terms[1], (std::pair<std::string, std::string>{"task", "RS-*"}));
  EXPECT_TRUE(harness::ParseCellFilter("").terms.empty());
}

TEST(CellFilter, EmptyFilterMatchesEverything) { EXPECT_EQ(CountMatches(""), 12u); }

TEST(CellFilter, GlobsAndAndsDifferentKeys) {
  EXPECT_EQ(CountMatches("method=psl"), 6u);
  EXPECT_EQ(CountMatches("task=RS-*"), 8u);
  EXPECT_EQ(CountMatches("method=psl,task=RS-*"), 4u);
  EXPECT_EQ(CountMatches("method=psl,task=RS-*,seed=1"), 2u);
  EXPECT_EQ(CountMatches("task=RS-?an"), 4u);
  EXPECT_EQ(CountMatches("method=sac"), 0u);
}

TEST(CellFilter, SameKeyOrsAndPipeListsAlternatives) {
  EXPECT_EQ(CountMatches("task=RS-Can,task=K-*"), 8u);
  EXPECT_EQ(CountMatches("task=RS-Can|K-MS-3"), 8u);
}

TEST(CellFilter, MatchesParametersAndBudgetKeys) {
  harness::Grid g = Load(R"(
name: filtp
budget: smoke
grid: {method: [psl, e2e], seq.pose_noise_sigma: [0, 0.1, 0.5]}
fixed: {task: RS-Can, seed: 0}
)");
  auto count = [&](const std::string& text) {
    harness::CellFilter f = harness::ParseCellFilter(text);
    size_t n = 0;
    for (const auto& c : g.cells) n += harness::Matches(f, c);
    return n;
  };
  EXPECT_EQ(count("seq.pose_noise_sigma=0.1"), 1u);
  EXPECT_EQ(count("seq.pose_noise_sigma=0.[15]"), 2u);
  EXPECT_EQ(count("seq.pose_noise_sigma=*"), 3u);  // e2e has no such key
  EXPECT_EQ(count("train_episodes=2"), 4u);
  EXPECT_EQ(count("budget=smoke"), 4u);
}

TEST(CellFilter, RejectsBadSyntax) {
  EXPECT_THROW(harness::ParseCellFilter("method"), harness::UsageError);
  EXPECT_THROW(harness::ParseCellFilter("=psl"), harness::UsageError);
  EXPECT_THROW(harness::ParseCellFilter("method="), harness::UsageError);
  EXPECT_THROW(harness::ParseCellFilter("method=psl,,task=x"), harness::UsageError);
}

TEST(CellFilter, UnknownKeySuggestsTheNearest) {
  harness::Grid g = FilterGrid();
  EXPECT_NO_THROW(harness::CheckFilterKeys(harness::ParseCellFilter("method=psl,rl.batch_size=256"), g));
  try {
    harness::CheckFilterKeys(harness::ParseCellFilter("mehtod=psl"), g);
    FAIL();
  } catch (const harness::UsageError& e) {
    EXPECT_STREQ(e.what(), "--filter: 'mehtod' is not a key of any cell of filt (did you mean 'method'?)");
  }
}

}  // namespace
}  // namespace grid_test

// Grounding region labels to the fixture scenes: each match stage, ambiguity and misses.
#include <gtest/gtest.h>

#include "methods/llm/prompt_library.h"
#include "methods/plan/ground.h"
#include "tests/llm/rs_fixtures.h"

namespace {

using methods::plan::GroundStatus;
using methods::plan::Grounder;
using methods::plan::MatchKind;

const methods::plan::SynonymTable& Synonyms() {
  static const llm::PromptLibrary library;
  return library.synonyms();
}

TEST(NormalizedTokens, LowerCasePunctuationArticlesPluralsAndDigits) {
  using methods::plan::NormalizedTokens;
  EXPECT_EQ(NormalizedTokens("The Bin1"), (std::vector<std::string>{"bin", "1"}));
  EXPECT_EQ(NormalizedTokens("square_nut"), (std::vector<std::string>{"square", "nut"}));
  EXPECT_EQ(NormalizedTokens("boxes of cereal!"), (std::vector<std::string>{"box", "of", "cereal"}));
  EXPECT_EQ(NormalizedTokens("glass"), (std::vector<std::string>{"glass"}));
  EXPECT_TRUE(NormalizedTokens("the").empty());
}

TEST(Grounder, ExactLabelGroundsToItsObject) {
  const auto scene = test_llm::PickPlaceScene("RS-Can");
  const auto g = Grounder(scene, Synonyms()).Ground("can");
  ASSERT_EQ(g.status, GroundStatus::kGrounded);
  EXPECT_EQ(g.match, MatchKind::kExact);
  EXPECT_EQ(g.target.object_index, 3);
  EXPECT_EQ(g.target.region_index, -1);
}

TEST(Grounder, NormalizedCaseDigitsAndPluralsGroundToTheRegion) {
  const auto scene = test_llm::PickPlaceScene("RS-Can");
  const Grounder grounder(scene, Synonyms());
  for (const char* label : {"Bin 1", "BIN #1", "the bin-1", "bins 1"}) {
    const auto g = grounder.Ground(label);
    ASSERT_EQ(g.status, GroundStatus::kGrounded) << label;
    EXPECT_EQ(g.match, MatchKind::kNormalized) << label;
    EXPECT_EQ(g.target.region_index, 0) << label;
  }
}

TEST(Grounder, SynonymsGroundWordsTheSceneDoesNotUse) {
  const auto scene = test_llm::PickPlaceScene("RS-Can");
  const Grounder grounder(scene, Synonyms());
  const auto box = grounder.Ground("container 2");
  ASSERT_EQ(box.status, GroundStatus::kGrounded);
  EXPECT_EQ(box.match, MatchKind::kSynonym);
  EXPECT_EQ(box.target.region_index, 1);
  const auto tin = grounder.Ground("tin");
  ASSERT_EQ(tin.status, GroundStatus::kGrounded);
  EXPECT_EQ(tin.target.object_index, 3);
}

TEST(Grounder, TokenOverlapGroundsLongerDescriptions) {
  const auto scene = test_llm::NutScene("RS-NutAssembly");
  const auto g = Grounder(scene, Synonyms()).Ground("shiny silver nut");
  ASSERT_EQ(g.status, GroundStatus::kGrounded);
  EXPECT_EQ(g.match, MatchKind::kTokenOverlap);
  EXPECT_EQ(g.target.object_index, 1);
  EXPECT_GE(g.score, Grounder::kMinOverlap);
}

TEST(Grounder, HeadOfAPrepositionalPhraseNamesTheThing) {
  envs::TaskInfo bins;  // Meta-World bin picking: a cube in the red bin, to go into the blue bin
  bins.name = "MW-BinPick";
  bins.objects = {test_llm::Object("cube", {"cube", "green cube"})};
  bins.regions = {test_llm::Region("red_bin", {"red bin"}), test_llm::Region("blue_bin", {"blue bin"})};
  const Grounder grounder(bins, Synonyms());
  const auto cube = grounder.Ground("cube in red bin");
  ASSERT_EQ(cube.status, GroundStatus::kGrounded);
  EXPECT_EQ(cube.target.object_index, 0);
  EXPECT_EQ(cube.target.region_index, -1);
  const auto nut = Grounder(test_llm::NutScene("RS-NutAssembly"), Synonyms()).Ground("silver nut on the left");
  ASSERT_EQ(nut.status, GroundStatus::kGrounded);
  EXPECT_EQ(nut.match, MatchKind::kExact);
  EXPECT_EQ(nut.target.object_index, 1);
  // A head that names nothing falls back to the whole phrase's overlap.
  const auto bin = grounder.Ground("thing in blue bin");
  ASSERT_EQ(bin.status, GroundStatus::kGrounded);
  EXPECT_EQ(bin.target.region_index, 1);
}

TEST(Grounder, AmbiguityIsReportedWithCandidatesNotGuessed) {
  const auto nuts = test_llm::NutScene("RS-NutAssembly");
  const auto nut = Grounder(nuts, Synonyms()).Ground("nut");
  EXPECT_EQ(nut.status, GroundStatus::kAmbiguous);
  EXPECT_EQ(nut.candidates.size(), 2u);
  const auto bins = test_llm::PickPlaceScene("RS-Can");
  const auto bin = Grounder(bins, Synonyms()).Ground("bin");
  EXPECT_EQ(bin.status, GroundStatus::kAmbiguous);
  EXPECT_EQ(bin.candidates.size(), 4u);
}

TEST(Grounder, AnotherNumberOrAnUnknownThingIsNoMatch) {
  const auto scene = test_llm::PickPlaceScene("RS-Can");
  const Grounder grounder(scene, Synonyms());
  EXPECT_EQ(grounder.Ground("bin 5").status, GroundStatus::kNoMatch);
  EXPECT_EQ(grounder.Ground("blue plate").status, GroundStatus::kNoMatch);
  EXPECT_EQ(grounder.Ground("the").status, GroundStatus::kEmptyLabel);
}

TEST(Grounder, PegLabelGroundsToTheRegionAndTheObjectItBelongsTo) {
  const auto scene = test_llm::NutScene("RS-NutRound");
  const auto g = Grounder(scene, Synonyms()).Ground("silver peg");
  ASSERT_EQ(g.status, GroundStatus::kGrounded);  // object peg2 and region peg2 are one target
  EXPECT_EQ(g.target.region_index, 1);
  EXPECT_EQ(g.target.object_index, 3);
}

TEST(Grounder, DoorHandleIsTheHandleRegionAndDoorIsTheDoor) {
  const auto scene = test_llm::DoorScene();
  const Grounder grounder(scene, Synonyms());
  const auto handle = grounder.Ground("door handle");
  ASSERT_EQ(handle.status, GroundStatus::kGrounded);
  EXPECT_EQ(handle.target.region_index, 0);
  EXPECT_EQ(handle.target.object_index, 0);
  const auto door = grounder.Ground("door");
  ASSERT_EQ(door.status, GroundStatus::kGrounded);
  EXPECT_EQ(door.target.region_index, -1);
  EXPECT_EQ(door.target.object_index, 0);
}

TEST(Grounder, ASceneWithoutColourLabelsCannotTellTheNutsApart) {
  envs::TaskInfo bare = test_llm::NutScene("RS-NutAssembly");
  for (auto& o : bare.objects) o.labels.clear();
  for (auto& r : bare.regions) r.labels.clear();
  // "gold nut" shares only "nut" with square_nut and round_nut: below the overlap threshold, so no match.
  EXPECT_EQ(Grounder(bare, Synonyms()).Ground("gold nut").status, GroundStatus::kNoMatch);
  EXPECT_EQ(Grounder(bare, Synonyms()).Ground("nut").status, GroundStatus::kAmbiguous);
  EXPECT_EQ(Grounder(bare, Synonyms()).Ground("square nut").status, GroundStatus::kGrounded);
}

}  // namespace

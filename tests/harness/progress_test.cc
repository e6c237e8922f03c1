// The run's ETA (harness/run/progress.h) and the episode count it is measured in (methods/evaluation.h).
#include <gtest/gtest.h>

#include <filesystem>

#include "harness/run/progress.h"
#include "harness/store/store.h"
#include "methods/evaluation.h"
#include "methods/method.h"

namespace {

methods::Budget MakeBudget(int64_t train, int64_t every, int64_t eval) {
  methods::Budget b;
  b.train_episodes = train;
  b.eval_every = every;
  b.eval_episodes = eval;
  return b;
}

// Counts the evaluation points the way a learner's loop meets them: before each training episode and at the end.
int64_t CountEvalPoints(const methods::Budget& b) {
  int64_t n = 0;
  for (int64_t done = 0; done <= b.train_episodes; ++done) n += methods::IsEvalPoint(b, done) ? 1 : 0;
  return n;
}

// A fresh store under the test's temporary directory.
harness::Store TempStore(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  harness::Store store = harness::Store::Open((dir / "psl.db").string());
  store.Migrate();
  return store;
}

// Records training episodes from..from+n-1 of `cell`.
void AddEpisodes(harness::Store& store, const std::string& cell, int from, int n) {
  for (int i = from; i < from + n; ++i)
    store.Exec("INSERT INTO episodes(cell_id, phase, ep_index, success, ep_return, length, stages_completed) "
               "VALUES ('" + cell + "', 'train', " + std::to_string(i) + ", 0, 0, 50, 0)");
}

TEST(PlannedEpisodes, LearnerRecordsTrainingPlusEveryEvaluationPoint) {
  // quick: 4000 training episodes, points at 0, 200, ..., 4000 (21 of them) x 10 episodes.
  EXPECT_EQ(methods::PlannedEpisodes(MakeBudget(4000, 200, 10), true), 4000 + 21 * 10);
  // A final point that is not a multiple of eval_every: 0, 3, 6, 7.
  EXPECT_EQ(methods::PlannedEpisodes(MakeBudget(7, 3, 2), true), 7 + 4 * 2);
  for (const auto& b : {MakeBudget(4000, 200, 10), MakeBudget(7, 3, 2), MakeBudget(2, 2, 2), MakeBudget(1, 5, 3),
                        MakeBudget(10, 1, 1)})
    EXPECT_EQ(methods::PlannedEpisodes(b, true), b.train_episodes + CountEvalPoints(b) * b.eval_episodes)
        << b.train_episodes << " every " << b.eval_every;
}

TEST(PlannedEpisodes, PlannerRunsOneEvaluation) {
  EXPECT_EQ(methods::PlannedEpisodes(MakeBudget(4000, 200, 50), false), 50);
  EXPECT_EQ(methods::PlannedEpisodes(MakeBudget(0, 200, 10), true), 10);
}

TEST(PlannedEpisodes, RegistryMarksThePlannersAsNotLearning) {
  for (const char* name : {"saycan", "scripted", "tamp"}) EXPECT_FALSE(methods::FindMethod(name)->learns) << name;
  for (const char* name : {"e2e", "psl", "random"}) EXPECT_TRUE(methods::FindMethod(name)->learns) << name;
}

TEST(EtaText, OneLongCellGetsAnEstimateFromItsEpisodes) {
  // 10 min for 1000 of 4210 episodes, no cell finished yet: 3210 left at 100 episodes/min.
  EXPECT_EQ(harness::EtaText(600, 1000, 4210, 0, 1), "32m06s");
  EXPECT_EQ(harness::EtaText(600, 4210, 4210, 0, 1), "0s");
  EXPECT_EQ(harness::EtaText(600, 5000, 4210, 0, 1), "0s");  // resumed cells can record more than planned
}

TEST(EtaText, FallsBackToCellsThenUnknown) {
  EXPECT_EQ(harness::EtaText(120, 0, 0, 1, 3), "4m00s");
  EXPECT_EQ(harness::EtaText(120, 0, 4210, 0, 3), "?");
  EXPECT_EQ(harness::EtaText(7200, 100, 400, 0, 1), "6h00m");
}

TEST(ProgressReporter, CountsOnlyTheEpisodesOfTheCellsItRuns) {
  // A second `run` of the same grid (another --filter) registers and runs other cells of the experiment while
  // this one runs: their episodes, old or new, must not show up in this run's count, rate or ETA.
  harness::Store store = TempStore("progress_test");
  AddEpisodes(store, "mine", 0, 3);    // resumed from a checkpoint: episodes before the run began
  AddEpisodes(store, "other", 0, 40);  // a done cell of the same experiment
  harness::ProgressReporter progress(&store, {"mine", "mine2"}, 100);
  EXPECT_EQ(progress.EpisodesSinceStart(), 0);
  AddEpisodes(store, "other", 40, 25);
  AddEpisodes(store, "third", 0, 7);
  EXPECT_EQ(progress.EpisodesSinceStart(), 0);
  AddEpisodes(store, "mine", 3, 4);
  AddEpisodes(store, "mine2", 0, 2);
  EXPECT_EQ(progress.EpisodesSinceStart(), 6);
}

TEST(ProgressReporter, AResumedCellsEarlierEpisodesAreNotLeftToDo) {
  // Two cells of 100 episodes each, one resumed from its checkpoint at episode 60: 40 + 100 are left to record, and
  // the share and ETA must be of those, not of all 200. (A cell resumed at episode ~2400 of 4210 printed
  // "episodes 62/4210 (1%) ... ETA 33m27s".)
  harness::Store store = TempStore("progress_resume_test");
  AddEpisodes(store, "resumed", 0, 60);
  harness::ProgressReporter progress(&store, {"resumed", "fresh"}, 200);
  EXPECT_EQ(progress.EpisodesToRecord(), 140);
  EXPECT_EQ(progress.EpisodesSinceStart(), 0);
}

}  // namespace

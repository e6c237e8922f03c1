// End-to-end learner tests on a real robosuite task (RS-Lift): the training loop's determinism, the shared
// evaluation protocol's curve points, and checkpoint/resume of an `e2e` cell.
#include <gtest/gtest.h>

#include "tests/rl/learner_helpers.h"

namespace methods::rl {
namespace {

using namespace methods::rl::testing;

TEST(Learner, E2EStateCellIsDeterministicAndEvaluatesAtEveryPoint) {
  const CellContext ctx = TinyCell("e2e", "RS-Lift", 4, {});
  MemoryRecorder a(ScratchDir("e2e_a")), b(ScratchDir("e2e_b"));
  RunCell(ctx, &a);
  RunCell(ctx, &b);
  ASSERT_EQ(a.curve.size(), 3u);  // episodes 0, 2, 4
  EXPECT_EQ(a.curve[0].episodes, 0);
  EXPECT_EQ(a.curve[2].episodes, 4);
  EXPECT_EQ(a.Phase("train").size(), 4u);
  EXPECT_EQ(a.Phase("eval").size(), 6u);
  EXPECT_GT(a.metrics.count("rl.critic_loss"), 0u);  // updates ran (seed phase of 10 agent steps)
  EXPECT_EQ(TrainReturns(a), TrainReturns(b));
  for (size_t i = 0; i < a.curve.size(); ++i) EXPECT_EQ(a.curve[i].return_mean, b.curve[i].return_mean) << i;
}

TEST(Learner, E2ECellResumesFromItsCheckpointExactly) {
  ExpectResumeMatchesUninterrupted(TinyCell("e2e", "RS-Lift", 6, {}), "e2e_resume", 3);
}

}  // namespace
}  // namespace methods::rl

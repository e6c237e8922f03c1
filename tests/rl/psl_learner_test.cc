// The `psl` method on a real robosuite task (RS-Lift): a cell killed mid-training resumes from its checkpoint
// exactly, and pixel (`wrist`) observations train at smoke size.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/rl/learner_helpers.h"

namespace methods::rl {
namespace {

using namespace methods::rl::testing;

TEST(Learner, PslCellKilledMidTrainingContinuesFromItsCheckpoint) {
  const CellContext ctx = TinyCell("psl", "RS-Lift", 6,
                                   {{"psl.obs", std::string("state_local")}, {"seq.pose", std::string("oracle")},
                                    {"seq.exec", std::string("teleport")}, {"seq.motion_plan", false}});
  ExpectResumeMatchesUninterrupted(ctx, "psl_resume", 3);
}

TEST(Learner, PslWristPixelsTrainAtSmokeSize) {
  const CellContext ctx = TinyCell("psl", "RS-Lift", 2,
                                   {{"psl.obs", std::string("wrist")}, {"seq.motion_plan", false},
                                    {"rl.batch_size", int64_t{4}}, {"rl.num_seed_frames", int64_t{40}}});
  MemoryRecorder rec(ScratchDir("psl_wrist"));
  RunCell(ctx, &rec);
  EXPECT_EQ(rec.curve.size(), 2u);
  EXPECT_GT(rec.metrics.count("rl.critic_loss"), 0u);
  EXPECT_TRUE(std::isfinite(rec.metrics.at("rl.critic_loss").begin()->second));
}

}  // namespace
}  // namespace methods::rl

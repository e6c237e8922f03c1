// The Sequencer on the Meta-World tasks (oracle poses, MuJoCo collision, planned teleport): each stage's pre-pose
// is reached on the Sawyer through envs/core's IK, and a few scripted low-level actions from those pre-poses
// (close and lift; open, or push along +y) meet the stage conditions and solve the task, so the learned policy
// starts its stages where the task can be finished.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "envs/registry.h"
#include "methods/seq/pose_source.h"
#include "methods/seq/sequencer.h"

namespace {

using methods::seq::Sequencer;

methods::seq::SeqConfig Config() {
  methods::seq::SeqConfig c;
  c.pose = methods::seq::PoseSource::kOracle;
  c.collision = methods::seq::Collision::kSim;
  c.exec = methods::seq::Exec::kTeleport;
  c.plan_time = 2.0;
  c.stage_timeout = 60;
  return c;
}

Eigen::VectorXd Action(double x, double y, double z, double grip) {
  Eigen::VectorXd a(4);
  a << x, y, z, grip;
  return a;
}

// Steps `a` until the Sequencer leaves `stage` or the env reports success; returns the last result.
envs::StepResult StepUntil(Sequencer* seq, const Eigen::VectorXd& a, int stage, int max_steps) {
  envs::StepResult r;
  for (int t = 0; t < max_steps; ++t) {
    r = seq->Step(a);
    if (r.success || seq->stage() != stage) break;
  }
  return r;
}

// Close the claws on the pre-posed object, then lift until the grasp condition ends stage 0 (or the task succeeds).
envs::StepResult GraspAndLift(Sequencer* seq) {
  for (int t = 0; t < 10; ++t) seq->Step(Action(0, 0, 0, 1));
  return StepUntil(seq, Action(0, 0, 1, 1), 0, 40);
}

class MetaWorldSequencer : public ::testing::TestWithParam<std::string> {};

TEST_P(MetaWorldSequencer, PrePosesAreReachedAndAShortScriptFromThemSolvesTheTask) {
  const std::string task = GetParam();
  int solved = 0;
  for (uint64_t seed : {0, 1, 2}) {
    SCOPED_TRACE(seed);
    const auto env = envs::MakeEnv(task);
    Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), Config());
    seq.Reset(seed);
    ASSERT_TRUE(seq.stats()[0].reached) << seq.stats()[0].failure << " err " << seq.stats()[0].reach_error_m;
    envs::StepResult r = GraspAndLift(&seq);
    if (seq.num_stages() > 1) {
      ASSERT_EQ(seq.stage(), 1);
      EXPECT_TRUE(seq.stats()[0].condition_met);  // grasped and lifted, not timed out
      ASSERT_TRUE(seq.stats()[1].reached) << seq.stats()[1].failure << " err " << seq.stats()[1].reach_error_m;
      // The place pre-pose assumes the scripted grasp: from it the ring (the cube) sits over the peg's axis (the
      // bin's centre), within 3 mm here. A learned grasp elsewhere shows as a larger held_offset_m in training.
      if (task != "MW-Hammer") {
        EXPECT_LT(seq.Metrics().at("seq.stage1.held_offset_m"), 0.005);
      }
      // BinPick and Assembly: let go over the bin / the peg; Hammer: drive the held hammer's head into the nail
      // along +y (the push pre-pose carries the hammer with the hand).
      const Eigen::VectorXd a = task == "MW-Hammer" ? Action(0, 1, 0, 1) : Action(0, 0, 0, -1);
      r = StepUntil(&seq, a, 1, 40);
    }
    EXPECT_TRUE(r.success);
    solved += r.success;
    EXPECT_EQ(seq.Metrics().at("seq.ik_failures"), 0);
  }
  EXPECT_EQ(solved, 3);
}

INSTANTIATE_TEST_SUITE_P(Tasks, MetaWorldSequencer,
                         ::testing::Values("MW-Assembly", "MW-Disassemble", "MW-Hammer", "MW-BinPick"),
                         [](const auto& info) {
                           std::string name = info.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

// Without the planner (the training setup of experiments/tableC2.yaml) every task's first pre-pose is reached.
TEST(MetaWorldSequencer, EveryFirstPrePoseIsReachedWithoutThePlanner) {
  methods::seq::SeqConfig c = Config();
  c.motion_plan = false;
  for (const char* task : {"MW-Assembly", "MW-Disassemble", "MW-Hammer", "MW-BinPick"}) {
    SCOPED_TRACE(task);
    const auto env = envs::MakeEnv(task);
    Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), c);
    for (uint64_t seed : {0, 1, 2}) {
      seq.Reset(seed);
      EXPECT_TRUE(seq.stats()[0].reached) << seed << " " << seq.stats()[0].failure << " err "
                                          << seq.stats()[0].reach_error_m;
    }
  }
}

// A grasp 3 cm along the handle from the scripted one (a learned grasp is often that far off: the ring sat 2.6-3.3
// cm off the peg's axis on average in training, methods/seq/README.md): the fixed place pre-pose (seq.place fixed)
// puts the ring that far off the peg and letting go fails; seq.place held takes the grasp as it is, the ring
// comes over the peg and letting go solves the task.
TEST(MetaWorldSequencer, AHeldPlaceTargetTakesTheGraspAsItIs) {
  for (const auto place : {methods::seq::PlaceTarget::kFixed, methods::seq::PlaceTarget::kHeld}) {
    const bool held = place == methods::seq::PlaceTarget::kHeld;
    SCOPED_TRACE(held ? "held" : "fixed");
    methods::seq::SeqConfig c = Config();
    c.place = place;
    const auto env = envs::MakeEnv("MW-Assembly");
    Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), c);
    seq.Reset(0);
    for (int t = 0; t < 3; ++t) seq.Step(Action(1, 0, 0, -1));  // slide 3 cm along the handle, claws open
    GraspAndLift(&seq);
    ASSERT_EQ(seq.stage(), 1);
    ASSERT_TRUE(seq.stats()[1].reached) << seq.stats()[1].failure;
    const double offset = seq.Metrics().at("seq.stage1.held_offset_m");
    if (held) {
      EXPECT_LT(offset, 0.006);
    } else {
      EXPECT_GT(offset, 0.025);
    }
    const envs::StepResult r = StepUntil(&seq, Action(0, 0, 0, -1), 1, 40);
    EXPECT_EQ(r.success, held);
  }
}

// Why MW-Assembly's learners settle beside the peg (methods/seq/README.md, "Place targets"): from the centred held
// pre-pose with the scripted grasp, still holding, the way down pays about what the start pays (3.1-3.3 per step)
// until the ring is below the peg top, where success pays 10; a move sideways pays 7.5 within a few steps.
TEST(MetaWorldSequencer, AssemblysRewardPaysForSidewaysNotForTheDescent) {
  std::vector<double> down, side;
  for (const bool sideways : {false, true}) {
    methods::seq::SeqConfig c = Config();
    c.place = methods::seq::PlaceTarget::kHeld;
    const auto env = envs::MakeEnv("MW-Assembly");
    Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), c);
    seq.Reset(0);
    GraspAndLift(&seq);
    ASSERT_EQ(seq.stage(), 1);
    for (int t = 0; t < 8; ++t) {
      const envs::StepResult r = seq.Step(sideways ? Action(1, 0, 0, 1) : Action(0, 0, -1, 1));
      (sideways ? side : down).push_back(r.reward);
      if (r.success) break;
    }
  }
  ASSERT_GE(down.size(), 3u);
  EXPECT_DOUBLE_EQ(down.back(), 10.0);  // the ring went down over the peg
  for (size_t t = 0; t + 1 < down.size(); ++t) EXPECT_LT(down[t] - down[0], 0.5) << "step " << t;
  EXPECT_GT(*std::max_element(side.begin(), side.end()) - side[0], 3.0);
}

// seq.place_dz moves the place pre-pose, and only it, up or down; the hand gets there.
TEST(MetaWorldSequencer, PlaceDzMovesOnlyThePlacePrePose) {
  double grasp_z[2], place_z[2];
  for (int k = 0; k < 2; ++k) {
    methods::seq::SeqConfig c = Config();
    c.place_dz = k == 0 ? 0.0 : -0.03;
    const auto env = envs::MakeEnv("MW-Assembly");
    Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), c);
    seq.Reset(0);
    grasp_z[k] = seq.target().pos_w.z();
    GraspAndLift(&seq);
    ASSERT_EQ(seq.stage(), 1);
    EXPECT_TRUE(seq.stats()[1].reached) << seq.stats()[1].failure << " err " << seq.stats()[1].reach_error_m;
    place_z[k] = seq.target().pos_w.z();
  }
  EXPECT_DOUBLE_EQ(grasp_z[1], grasp_z[0]);
  EXPECT_NEAR(place_z[1] - place_z[0], -0.03, 1e-12);
}

// MW-Assembly's peg moves from episode to episode: the place pre-pose and the place condition follow it.
TEST(MetaWorldSequencer, AssemblyPegRegionFollowsThePegBody) {
  const auto env = envs::MakeEnv("MW-Assembly");
  for (uint64_t seed : {0, 7}) {
    env->Reset(seed);
    const Eigen::Vector3d peg = methods::seq::BodyPosition(*env, 1);
    const Eigen::Vector3d c = methods::seq::RegionCenter(*env, 0);
    EXPECT_DOUBLE_EQ(c.x(), peg.x());
    EXPECT_DOUBLE_EQ(c.y(), peg.y());
    EXPECT_DOUBLE_EQ(c.z(), env->task().regions[0].center_w.z());
  }
}

}  // namespace

// The Sequencer on real robosuite tasks (oracle poses, MuJoCo collision, teleport: the fast configuration).
#include "methods/seq/sequencer.h"

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "envs/core/ik.h"
#include "envs/registry.h"
#include "methods/seq/motion.h"
#include "methods/seq/pose_source.h"

namespace {

// An OSC action of the Panda: translation, no rotation, gripper (+1 closes).
Eigen::VectorXd Action7(double x, double y, double z, double grip) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(7);
  a << x, y, z, 0, 0, 0, grip;
  return a;
}

methods::seq::SeqConfig FastConfig() {
  methods::seq::SeqConfig c;
  c.pose = methods::seq::PoseSource::kOracle;
  c.collision = methods::seq::Collision::kSim;
  c.exec = methods::seq::Exec::kTeleport;
  c.plan_time = 2.0;
  return c;
}

TEST(GroundPlanExact, CanPlanGroundsToTheCanAndItsCompartment) {
  const auto env = envs::MakeEnv("RS-Can");
  const std::vector<methods::seq::SeqStep> steps = methods::seq::GroundPlanExact(env->task());
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].condition, methods::seq::Condition::kGrasp);
  EXPECT_EQ(env->task().objects[steps[0].object].name, "can");
  EXPECT_EQ(steps[1].condition, methods::seq::Condition::kPlace);
  ASSERT_GE(steps[1].region, 0);
  EXPECT_EQ(env->task().regions[steps[1].region].object_index, steps[1].object);
}

TEST(GroundPlanExact, UnknownLabelIsAnErrorNamingIt) {
  envs::TaskInfo task;
  task.name = "T";
  task.plan = {{"teapot", "grasp"}};
  EXPECT_THROW(
      {
        try {
          methods::seq::GroundPlanExact(task);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("teapot"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

TEST(ShapeCenterOffset, ZeroForTheCanAndTowardTheHandleForTheNut) {
  const auto can_env = envs::MakeEnv("RS-Can");
  can_env->Reset(1);
  EXPECT_LT(methods::seq::ShapeCenterOffset(*can_env, 0).norm(), 1e-9);  // a cylinder centred on its origin
  const auto nut_env = envs::MakeEnv("RS-NutSquare");
  nut_env->Reset(1);
  const Eigen::Vector3d offset = methods::seq::ShapeCenterOffset(*nut_env, 0);
  EXPECT_GT(offset.head<2>().norm(), 0.01);  // the handle sticks out of the ring on one side
  EXPECT_LT(std::abs(offset.z()), 1e-6);     // flat: ring and handle share their height
  const std::optional<Eigen::Vector3d> handle = methods::seq::SitePosition(*nut_env, "square_nut_handle_site");
  ASSERT_TRUE(handle.has_value());
  const Eigen::Vector3d to_handle = *handle - methods::seq::BodyPosition(*nut_env, 0);
  EXPECT_GT(offset.head<2>().dot(to_handle.head<2>()), 0);  // from the ring centre toward the handle
}

TEST(VisionSnapshot, NutEstimateIsTheRingCentreWithinOneCentimetre) {
  const auto env = envs::MakeEnv("RS-NutSquare");
  methods::seq::VisionViews raw;
  raw.model_center_offset = false;  // the raw box centre sits between ring and handle
  double corrected_sum = 0, raw_sum = 0;
  for (uint64_t seed : {0u, 1u, 2u, 3u}) {
    env->Reset(seed);
    const Eigen::Vector3d truth = methods::seq::BodyPosition(*env, 0);
    const methods::seq::SceneSnapshot snap = methods::seq::VisionSnapshot(*env, methods::seq::VisionViews{});
    const methods::seq::SceneSnapshot uncorrected = methods::seq::VisionSnapshot(*env, raw);
    ASSERT_TRUE(snap.object_pos_w[0].has_value() && uncorrected.object_pos_w[0].has_value());
    EXPECT_LT((*snap.object_pos_w[0] - truth).norm(), 0.01) << "seed " << seed;
    corrected_sum += (*snap.object_pos_w[0] - truth).norm();
    raw_sum += (*uncorrected.object_pos_w[0] - truth).norm();
  }
  EXPECT_LT(corrected_sum, 0.5 * raw_sum);  // measured: 3 mm vs 12 mm median over 50 resets
}

TEST(VisionSnapshot, DoorHandleTargetIsWithinOneCentimetreOfTheTrueHandleSite) {
  // The grasp target is estimate + (site - latch origin); the estimate's model offset must come from the handle
  // bar a camera sees, not from the latch's hook behind the panel (which put it ~6 cm off).
  const auto env = envs::MakeEnv("RS-Door");
  const int handle = 1;
  ASSERT_EQ(env->task().objects[handle].name, "door_handle");
  EXPECT_TRUE(methods::seq::ObjectMoves(*env, handle));  // hinged latch: estimated as its body origin
  for (uint64_t seed : {0u, 1u, 2u}) {
    env->Reset(seed);
    const methods::seq::SceneSnapshot snap = methods::seq::VisionSnapshot(*env, methods::seq::VisionViews{});
    ASSERT_TRUE(snap.object_pos_w[handle].has_value()) << "seed " << seed;
    const Eigen::Vector3d body = methods::seq::BodyPosition(*env, handle);
    const Eigen::Vector3d site = *methods::seq::SitePosition(*env, "door_handle_site");
    const Eigen::Vector3d target = *snap.object_pos_w[handle] + (site - body);
    EXPECT_LT((target - site).norm(), 0.01) << "seed " << seed;  // measured: 3.9 mm median over 50 resets
  }
}

TEST(SeqIk, ReachesAPoseInFrontOfTheRobot) {
  const auto env = envs::MakeEnv("RS-Lift");
  const envs::Obs obs = env->Reset(3);
  envs::IkSolver solver(*env);
  envs::Rng rng(3);
  const Eigen::Vector3d target = obs.ee_pos_w + Eigen::Vector3d(0.05, -0.08, -0.1);
  const envs::IkResult ik =
      solver.Solve({target, obs.ee_quat_w}, obs.joint_pos, env->data(), &rng, methods::seq::SeqIkOptions());
  ASSERT_EQ(ik.status, envs::IkStatus::kSuccess);
  env->TeleportArm(ik.q);
  const Eigen::Vector3d site = Eigen::Map<const Eigen::Vector3d>(env->data()->site_xpos + 3 * env->ee_site_id());
  EXPECT_LT((site - target).norm(), 0.003);
}

TEST(Sequencer, ResetMovesTheGripToTheCanAndTimeoutMovesItToTheBin) {
  const auto env = envs::MakeEnv("RS-Can");
  methods::seq::Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), FastConfig());
  const envs::Obs obs = seq.Reset(0);
  ASSERT_EQ(seq.stage(), 0);
  EXPECT_TRUE(seq.stats()[0].reached) << seq.stats()[0].failure << " err " << seq.stats()[0].reach_error_m;
  const Eigen::Vector3d can = methods::seq::BodyPosition(*env, seq.plan()[0].object);
  EXPECT_LT((obs.ee_pos_w - can).norm(), 0.03);
  Eigen::VectorXd open = Eigen::VectorXd::Zero(7);
  open[6] = -1;
  for (int i = 0; i < 25; ++i) seq.Step(open);
  EXPECT_EQ(seq.stage(), 1);  // stage 0 timed out after H_l = 25 steps
  EXPECT_TRUE(seq.stats()[0].timed_out);
  EXPECT_TRUE(seq.stats()[1].reached) << seq.stats()[1].failure << " err " << seq.stats()[1].reach_error_m;
  const auto m = seq.Metrics();
  EXPECT_EQ(m.at("seq.stage0.steps"), 25);
  EXPECT_EQ(m.at("seq.ik_failures"), 0);
  EXPECT_LT(m.at("seq.stage0.object_moved_m"), 0.005);  // teleport sets the joints: the can stays put
  EXPECT_EQ(m.count("seq.stage1.object_moved_m"), 0u);  // a place stage has no grasp object
}

// The learner's episode has the same length whatever the moves' execution: a tracked path's env steps do not
// count toward the task horizon, one step per move does (the teleport's settling step).
TEST(Sequencer, HorizonCountsOneStepPerMoveInTeleportAndTrack) {
  for (const methods::seq::Exec exec : {methods::seq::Exec::kTeleport, methods::seq::Exec::kTrack}) {
    SCOPED_TRACE(exec == methods::seq::Exec::kTrack ? "track" : "teleport");
    const auto env = envs::MakeEnv("RS-Can");
    methods::seq::SeqConfig config = FastConfig();
    config.exec = exec;
    methods::seq::Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), config);
    seq.Reset(3);
    Eigen::VectorXd open = Eigen::VectorXd::Zero(7);
    open[6] = -1;
    int caller_steps = 0;
    bool truncated = false;
    while (!truncated && caller_steps < 10 * env->task().horizon) {
      const envs::StepResult r = seq.Step(open);
      ASSERT_FALSE(r.terminated) << r.error;
      truncated = r.truncated;
      ++caller_steps;
    }
    ASSERT_TRUE(truncated);
    ASSERT_EQ(seq.stage(), 1);  // the reset's move and stage 1's (stage 0 timed out)
    EXPECT_EQ(caller_steps, env->task().horizon - 2);
    EXPECT_EQ(seq.horizon_steps(), env->task().horizon);
    const int motion_steps = seq.stats()[0].motion_steps + seq.stats()[1].motion_steps;
    EXPECT_EQ(env->steps(), caller_steps + motion_steps);
    if (exec == methods::seq::Exec::kTrack) {
      EXPECT_GT(seq.stats()[0].motion_steps, 1);  // the tracked paths took many env steps, yet cost two
      EXPECT_GT(seq.stats()[1].motion_steps, 1);
    } else {
      EXPECT_EQ(motion_steps, 2);
    }
  }
}

// A tracked grasp comes down onto the can from above instead of sweeping through it (before: moved 33 mm median,
// and a close-and-lift grasped on 8 of 20 seeds; methods/seq/README.md "Tracked grasps come down from above").
TEST(Sequencer, TrackedGraspLeavesTheCanWhereItStoodAndGraspable) {
  const auto env = envs::MakeEnv("RS-Can");
  methods::seq::SeqConfig config = FastConfig();
  config.exec = methods::seq::Exec::kTrack;
  methods::seq::Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), config);
  Eigen::VectorXd close = Eigen::VectorXd::Zero(7);
  close[6] = 1;
  Eigen::VectorXd lift = close;
  lift[2] = 0.4;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    SCOPED_TRACE(seed);
    seq.Reset(seed);
    const methods::seq::StageStats& st = seq.stats()[0];
    EXPECT_TRUE(st.approached);
    EXPECT_TRUE(st.reached) << st.failure;
    EXPECT_LT(st.object_moved_m, 0.005);
    for (int k = 0; k < 24 && seq.stage() == 0; ++k) seq.Step(k < 8 ? close : lift);
    EXPECT_TRUE(seq.stats()[0].condition_met);
  }
}

// A nut is grasped by its handle, 5-6 cm from its ring, with the hand turned to the nut's yaw; the place move turns the
// hand back to the reset orientation and the ring swings around it. The fixed place pre-pose (the official peg +
// [-0.065, 0, 0.15]) fits one way round, so on some seeds it leaves the ring far off the peg (training's
// seq.stage1.held_offset_m averaged 7-9 cm on RS-NutAssembly); seq.place held carries the hand-to-ring vector through
// the turn, so the ring comes over the peg and letting go drops it on.
TEST(Sequencer, AHeldPlaceCarriesTheNutsRingThroughTheHandsTurn) {
  for (const char* task : {"RS-NutRound", "RS-NutSquare"}) {
    for (const auto place : {methods::seq::PlaceTarget::kFixed, methods::seq::PlaceTarget::kHeld}) {
      const bool held = place == methods::seq::PlaceTarget::kHeld;
      SCOPED_TRACE(std::string(task) + (held ? " held" : " fixed"));
      methods::seq::SeqConfig config = FastConfig();
      config.motion_plan = false;  // the training setup
      config.place = place;
      const auto env = envs::MakeEnv(task);
      methods::seq::Sequencer seq(env.get(), methods::seq::GroundPlanExact(env->task()), config);
      double worst = 0;
      int solved = 0, grasped = 0;
      for (uint64_t seed = 0; seed < 6; ++seed) {
        seq.Reset(seed);
        // The pre-pose is 3 cm above the handle as the nut was at reset, 6 cm above where it lands (robosuite drops
        // it): down to the handle with the fingers open, close, then lift until the grasp condition ends stage 0.
        const int nut = seq.plan()[0].object;
        for (int down = 0; down < 20; ++down) {
          const double hand_z = seq.Step(Action7(0, 0, -1, -1)).obs.ee_pos_w.z();
          if (hand_z < methods::seq::BodyPosition(*env, nut).z() + 0.005) break;
        }
        for (int c = 0; c < 6; ++c) seq.Step(Action7(0, 0, 0, 1));
        for (int up = 0; up < 15 && seq.stage() == 0; ++up) seq.Step(Action7(0, 0, 1, 1));
        if (seq.stage() != 1 || !seq.stats()[0].condition_met) continue;
        ++grasped;
        EXPECT_TRUE(seq.stats()[1].reached) << seq.stats()[1].failure;
        worst = std::max(worst, seq.Metrics().at("seq.stage1.held_offset_m"));
        envs::StepResult r;
        for (int k = 0; k < 25 && !r.success; ++k) r = seq.Step(Action7(0, 0, 0, -1));
        solved += r.success;
      }
      // The measurement methods/seq/README.md quotes.
      std::printf("%s %s: worst ring-to-peg %.2f cm, on the peg %d of %d grasped\n", task, held ? "held" : "fixed",
                  100 * worst, solved, grasped);
      EXPECT_GE(grasped, 5);
      if (held) {
        EXPECT_LT(worst, 0.015);
        EXPECT_EQ(solved, grasped);
      } else {
        EXPECT_GT(worst, 0.05);
        EXPECT_LT(solved, grasped);
      }
    }
  }
}

TEST(Sequencer, EmptyPlanIsRejected) {
  const auto env = envs::MakeEnv("RS-Lift");
  EXPECT_THROW(methods::seq::Sequencer(env.get(), {}, FastConfig()), std::invalid_argument);
}

}  // namespace

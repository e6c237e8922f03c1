// The pointcloud checker that ArmMotion builds from a vision snapshot of a real robosuite scene (RS-Can).
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "envs/core/ik.h"
#include "envs/registry.h"
#include "methods/planning/sim_checker.h"
#include "methods/seq/motion.h"
#include "methods/seq/pose_source.h"
#include "methods/seq/sequencer.h"

namespace {

methods::seq::SeqConfig VisionConfig() {
  methods::seq::SeqConfig c;
  c.pose = methods::seq::PoseSource::kVision;
  c.collision = methods::seq::Collision::kPointcloud;
  return c;
}

// Arm joints that put the grip site at p with the reset orientation (position only if need be).
Eigen::VectorXd ArmAt(const envs::Env& env, const envs::Obs& reset, const Eigen::Vector3d& p) {
  envs::IkSolver solver(env);
  envs::Rng rng(7);
  const envs::IkResult ik = solver.Solve({p, reset.ee_quat_w}, reset.joint_pos, env.data(), &rng,
                                         methods::seq::SeqIkOptions());
  EXPECT_LT(ik.pos_error, 0.01);
  return ik.q;
}

TEST(ArmMotionPointCloud, BinWallsAndTheSupportAreObstaclesWhenNothingIsHeldOrTargeted) {
  const auto env = envs::MakeEnv("RS-Can");
  const envs::Obs reset = env->Reset(0);
  methods::seq::ArmMotion motion(env.get(), VisionConfig(), 1);
  const methods::seq::SceneSnapshot snap = methods::seq::VisionSnapshot(*env, methods::seq::VisionViews{});
  methods::seq::MotionContext context;  // held_object = target_object = -1, which is also vision::kLabelScene
  context.cloud = &snap.cloud;
  const auto checker = motion.MakeChecker(context);
  const planning::SimChecker truth(motion.robot(), env->data());
  EXPECT_TRUE(checker->IsValid(reset.joint_pos));
  // The grip site in the source bin's +x wall (x 0.29..0.31, top at 0.90), and between the robot and the bins under
  // the height of their floors (an invisible support plane in the model: the cameras see only the bin floors).
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.30, -0.25, 0.87), Eigen::Vector3d(-0.25, 0.0, 0.79)}) {
    const Eigen::VectorXd q = ArmAt(*env, reset, p);
    EXPECT_FALSE(truth.IsValid(q)) << p.transpose();
    EXPECT_FALSE(checker->IsValid(q)) << p.transpose();
  }
  // Above the wall it is free.
  const Eigen::VectorXd above = ArmAt(*env, reset, Eigen::Vector3d(0.30, -0.25, 1.05));
  EXPECT_TRUE(truth.IsValid(above));
  EXPECT_TRUE(checker->IsValid(above));
}

TEST(ArmMotionPointCloud, TheTargetObjectLeavesTheSceneAndTheBinsStay) {
  const auto env = envs::MakeEnv("RS-Can");
  const envs::Obs reset = env->Reset(0);  // the can stands near the source bin's centre, ~20 cm from its walls
  methods::seq::ArmMotion motion(env.get(), VisionConfig(), 1);
  const methods::seq::SceneSnapshot snap = methods::seq::VisionSnapshot(*env, methods::seq::VisionViews{});
  ASSERT_TRUE(snap.object_pos_w[0].has_value());
  const Eigen::Vector3d can = *snap.object_pos_w[0];
  methods::seq::MotionContext context;
  context.cloud = &snap.cloud;
  // The grasp pose (grip site at the can's centre): the fingers straddle it, the palm is a few mm over its top.
  const Eigen::VectorXd at_can = ArmAt(*env, reset, can);
  EXPECT_FALSE(motion.MakeChecker(context)->IsValid(at_can));  // the can is an obstacle
  context.target_object = 0;
  const auto grasp = motion.MakeChecker(context);
  EXPECT_TRUE(grasp->IsValid(at_can));  // about to be grasped: allowed
  EXPECT_FALSE(grasp->IsValid(ArmAt(*env, reset, Eigen::Vector3d(0.30, -0.25, 0.87))));  // the wall stays
}

}  // namespace

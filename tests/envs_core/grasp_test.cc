// Physical grasping through the public Env API: the finger pads hold a 4 cm cube while the arm lifts and
// moves it (no slipping), and IsGrasped reports the two-pad contact.
#include <gtest/gtest.h>

#include "envs/core/mujoco_env.h"
#include "envs/core/table_cube_task.h"

namespace envs {
namespace {

// Drives the grip site toward `goal` with goal-seeking OSC deltas for `steps` steps, gripper command fixed.
Obs MoveTo(Env* env, Obs obs, const Eigen::Vector3d& goal, double gripper, int steps) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(7);
  a[6] = gripper;
  for (int t = 0; t < steps; ++t) {
    a.head<3>() = ((goal - obs.ee_pos_w) / 0.05).cwiseMax(-1).cwiseMin(1);
    obs = env->Step(a).obs;
  }
  return obs;
}

TEST(Grasp, PadsHoldCubeWhileLiftingAndCarrying) {
  auto env = MakeMujocoEnv(MakeTableCubeTask());
  Obs obs = env->Reset(4);
  const Eigen::Vector3d cube0 = env->GetState().objects[0].pos_w;
  obs = MoveTo(env.get(), obs, cube0 + Eigen::Vector3d(0, 0, 0.08), -1, 15);  // above, open
  obs = MoveTo(env.get(), obs, cube0 + Eigen::Vector3d(0, 0, 0.0), -1, 12);   // down around the cube
  EXPECT_FALSE(env->IsGrasped(0));
  obs = MoveTo(env.get(), obs, cube0, 1, 10);  // close
  EXPECT_TRUE(env->IsGrasped(0));
  const Eigen::Vector3d lift_goal = cube0 + Eigen::Vector3d(0.1, 0.1, 0.15);
  obs = MoveTo(env.get(), obs, lift_goal, 1, 25);  // lift and carry
  const Eigen::Vector3d cube1 = env->GetState().objects[0].pos_w;
  EXPECT_TRUE(env->IsGrasped(0));
  EXPECT_TRUE(env->Success());
  EXPECT_GT(cube1.z() - cube0.z(), 0.12);
  // No slip: the cube stays centred between the pads, at the grip site.
  EXPECT_LT((cube1 - obs.ee_pos_w).norm(), 0.015);
  EXPECT_NEAR(obs.gripper_opening, 0.04, 0.004);  // fingers stopped by the 4 cm cube
  obs = MoveTo(env.get(), obs, lift_goal, -1, 10);  // open: the cube drops
  EXPECT_FALSE(env->IsGrasped(0));
  EXPECT_LT(env->GetState().objects[0].pos_w.z(), cube1.z() - 0.05);
}

}  // namespace
}  // namespace envs

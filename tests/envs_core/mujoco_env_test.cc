// The generic MuJoCo Env on the core reference task: reset, determinism, bad input, gripper and OSC behaviour.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <limits>

#include "envs/core/mujoco_env.h"
#include "envs/core/panda.h"
#include "envs/core/table_cube_task.h"

namespace envs {
namespace {

std::unique_ptr<Env> MakeEnv() { return MakeMujocoEnv(MakeTableCubeTask()); }

Eigen::VectorXd Zero7() { return Eigen::VectorXd::Zero(7); }

// Angle between two orientations, rad.
double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

TEST(MujocoEnv, ResetPlacesArmNearQ0WithNoise) {
  auto env = MakeEnv();
  const Obs obs = env->Reset(7);
  double max_dev = 0;
  bool any_noise = false;
  for (int i = 0; i < 7; ++i) {
    const double dev = std::abs(obs.joint_pos[i] - panda::kInitQpos[i]);
    max_dev = std::max(max_dev, dev);
    any_noise = any_noise || dev > 1e-6;
  }
  EXPECT_TRUE(any_noise);
  EXPECT_LT(max_dev, 0.1);  // 5 sigma
  EXPECT_NEAR(obs.gripper_opening, 0.08, 1e-9);
  EXPECT_EQ(env->task().action_dim, 7);
  // robosuite's Panda starts with the TCP about 0.46 m in front of the base, about 0.1 m above the table.
  EXPECT_NEAR(obs.ee_pos_w.x(), -0.10, 0.03);
  EXPECT_NEAR(obs.ee_pos_w.z(), 1.01, 0.03);
}

TEST(MujocoEnv, SameSeedSameTrajectory) {
  auto run = [](uint64_t seed) {
    auto env = MakeEnv();
    env->Reset(seed);
    std::vector<double> trace;
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int t = 0; t < 15; ++t) {
      Eigen::VectorXd a(7);
      for (int i = 0; i < 7; ++i) a[i] = u(rng);
      const StepResult r = env->Step(a);
      for (int i = 0; i < 3; ++i) trace.push_back(r.obs.ee_pos_w[i]);
      trace.push_back(env->GetState().objects[0].pos_w.x());
    }
    return trace;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(MujocoEnv, ResetAfterAnEpisodeEqualsAFreshReset) {
  auto used = MakeEnv();
  used->Reset(1);
  Eigen::VectorXd a = Eigen::VectorXd::Constant(7, 0.7);
  for (int t = 0; t < 10; ++t) used->Step(a);
  const Obs again = used->Reset(8);
  const Obs fresh = MakeEnv()->Reset(8);
  EXPECT_EQ(again.joint_pos, fresh.joint_pos);
  EXPECT_EQ(again.ee_pos_w, fresh.ee_pos_w);
  EXPECT_EQ(used->steps(), 0);
  auto other = MakeEnv();
  other->Reset(8);
  EXPECT_EQ(used->Step(a).obs.ee_pos_w, other->Step(a).obs.ee_pos_w);  // gripper and OSC state reset too
}

TEST(MujocoEnv, TorquesStayWithinMotorLimits) {
  auto env = MakeEnv();
  env->Reset(9);
  const mjModel* m = env->model();
  std::mt19937_64 rng(1);
  std::bernoulli_distribution coin;
  Eigen::VectorXd a(7);
  for (int t = 0; t < 20; ++t) {
    for (int i = 0; i < 7; ++i) a[i] = coin(rng) ? 1.0 : -1.0;
    env->Step(a);
    for (int i = 0; i < 7; ++i) {
      const int act = mj_name2id(m, mjOBJ_ACTUATOR, panda::ArmActuatorName(i).c_str());
      const double limit = i < 5 ? 80.0 : 12.0;
      EXPECT_LE(std::abs(env->data()->ctrl[act]), limit + 1e-9) << "joint " << i + 1;
    }
  }
}

TEST(MujocoEnv, RejectsWrongSizeAndNonFiniteActions) {
  auto env = MakeEnv();
  env->Reset(0);
  EXPECT_THROW(env->Step(Eigen::VectorXd::Zero(6)), std::invalid_argument);
  Eigen::VectorXd a = Zero7();
  a[2] = std::numeric_limits<double>::quiet_NaN();
  try {
    env->Step(a);
    FAIL() << "NaN action accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("entry 2 is not finite"), std::string::npos) << e.what();
  }
  a[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(env->Step(a), std::invalid_argument);
  EXPECT_THROW(env->StepJointTarget(Eigen::VectorXd::Zero(3), 0.0), std::invalid_argument);
  EXPECT_THROW(env->Render({"no_such_camera", 8, 8}), std::invalid_argument);
  EXPECT_EQ(env->steps(), 0);
}

TEST(MujocoEnv, OutOfRangeActionsAreClipped) {
  auto a_env = MakeEnv();
  auto b_env = MakeEnv();
  a_env->Reset(5);
  b_env->Reset(5);
  Eigen::VectorXd big = Zero7(), one = Zero7();
  big[0] = 10.0;
  one[0] = 1.0;
  EXPECT_EQ(a_env->Step(big).obs.ee_pos_w, b_env->Step(one).obs.ee_pos_w);
}

// The command state moves 0.25 per step: a full stroke (open -> closed target) takes exactly 8 steps. The
// fingers follow the targets with the Panda servo's lag (kp 1000, damping 100, armature 1: about 0.1 s).
TEST(MujocoEnv, GripperCommandStrokeTakes8StepsAndFingersFollow) {
  auto env = MakeEnv();
  env->Reset(1);
  const mjModel* m = env->model();
  const int left = mj_name2id(m, mjOBJ_ACTUATOR, panda::kLeftFingerActuator);
  const int right = mj_name2id(m, mjOBJ_ACTUATOR, panda::kRightFingerActuator);
  auto target_opening = [&] { return env->data()->ctrl[left] - env->data()->ctrl[right]; };
  Eigen::VectorXd a = Zero7();
  a[6] = -1;
  for (int t = 0; t < 4; ++t) env->Step(a);  // from the half-open start state to fully open
  EXPECT_NEAR(target_opening(), 0.08, 1e-9);
  for (int t = 0; t < 4; ++t) env->Step(a);
  EXPECT_GT(env->Step(a).obs.gripper_opening, 0.074);  // within the frictionloss deadband (1 mm/finger)
  a[6] = 1;
  for (int t = 0; t < 7; ++t) env->Step(a);
  EXPECT_GT(target_opening(), 0.005);  // 7 steps: not yet at the closed target
  env->Step(a);
  EXPECT_NEAR(target_opening(), 0.0, 1e-9);  // 8 steps: closed target
  double opening = 1;
  for (int t = 0; t < 4; ++t) opening = env->Step(a).obs.gripper_opening;
  EXPECT_LT(opening, 0.005);  // fingers closed (nothing between them)
  a[6] = -1;
  for (int t = 0; t < 12; ++t) opening = env->Step(a).obs.gripper_opening;
  EXPECT_GT(opening, 0.074);
}

// robosuite semantics: a delta action sets goal = ee + 0.05 a once per step, so reaching a goal 5 cm away
// means commanding the remaining offset each step (what a policy does); zero deltas then hold the pose.
TEST(OscPose, FiveCentimetreStepSettlesWithin5mmIn10Steps) {
  for (int axis = 0; axis < 3; ++axis) {
    auto env = MakeEnv();
    Obs obs = env->Reset(11);
    Eigen::Vector3d goal = obs.ee_pos_w;
    goal[axis] += axis == 2 ? -0.05 : 0.05;
    Eigen::VectorXd a = Zero7();
    a.head<3>() = (goal - obs.ee_pos_w) / 0.05;
    obs = env->Step(a).obs;
    double err = 1;
    for (int t = 1; t < 10; ++t) {
      a.head<3>() = ((goal - obs.ee_pos_w) / 0.05).cwiseMax(-1).cwiseMin(1);
      obs = env->Step(a).obs;
      err = (goal - obs.ee_pos_w).norm();
    }
    EXPECT_LT(err, 0.005) << "axis " << axis;
    // Then zero deltas: the controller holds where it is (no drift).
    const Eigen::Vector3d held = obs.ee_pos_w;
    for (int t = 0; t < 10; ++t) obs = env->Step(Zero7()).obs;
    EXPECT_LT((obs.ee_pos_w - held).norm(), 0.005) << "axis " << axis;
  }
}

// Rotations about world y and z (tool yaw). About world x the uncoupled law (robosuite's uncouple_pos_ori,
// which ignores the position/orientation cross terms of Lambda) converges slowly with a translation swing
// of several cm on this arm; that is the controller PSL trains with, so it is kept (envs/README.md, "Controllers").
TEST(OscPose, OrientationStepOf03RadSettlesIn10Steps) {
  for (int axis = 1; axis < 3; ++axis) {
    auto env = MakeEnv();
    Obs obs = env->Reset(12);
    Eigen::Vector3d rotvec = Eigen::Vector3d::Zero();
    rotvec[axis] = 0.3;
    const Eigen::Quaterniond goal = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, rotvec.normalized())) * obs.ee_quat_w;
    const Eigen::Vector3d start_pos = obs.ee_pos_w;
    Eigen::VectorXd a = Zero7();
    for (int t = 0; t < 10; ++t) {
      // Remaining rotation as a world-frame axis-angle, commanded like a policy would.
      const Eigen::AngleAxisd remaining(goal * obs.ee_quat_w.inverse());
      a.segment<3>(3) = (remaining.angle() * remaining.axis() / 0.5).cwiseMax(-1).cwiseMin(1);
      a.head<3>() = ((start_pos - obs.ee_pos_w) / 0.05).cwiseMax(-1).cwiseMin(1);
      obs = env->Step(a).obs;
    }
    EXPECT_LT(AngleBetween(goal, obs.ee_quat_w), 0.03) << "axis " << axis;
    EXPECT_LT((obs.ee_pos_w - start_pos).norm(), 0.01) << "axis " << axis;
  }
}

TEST(OscPose, SingleDeltaMovesTowardCommandAndComesToRest) {
  auto env = MakeEnv();
  const Obs start = env->Reset(13);
  Eigen::VectorXd a = Zero7();
  a[1] = 1.0;
  Obs obs = env->Step(a).obs;
  for (int t = 0; t < 15; ++t) obs = env->Step(Zero7()).obs;
  EXPECT_GT(obs.ee_pos_w.y() - start.ee_pos_w.y(), 0.003);  // moved toward +y
  EXPECT_LT(obs.joint_vel.norm(), 0.01);                      // and stopped
}

TEST(JointTarget, ReachesTargetWithin10Steps) {
  auto env = MakeEnv();
  const Obs start = env->Reset(14);
  Eigen::VectorXd target = start.joint_pos;
  target[0] += 0.3;
  target[3] += 0.2;
  Obs obs;
  for (int t = 0; t < 10; ++t) obs = env->StepJointTarget(target, 0.0).obs;
  EXPECT_LT((obs.joint_pos - target).cwiseAbs().maxCoeff(), 0.01);
}

TEST(MujocoEnv, TeleportCarriesHeldObject) {
  auto env = MakeEnv();
  env->Reset(2);
  const Eigen::Vector3d ee0 = Eigen::Map<const Eigen::Vector3d>(env->data()->site_xpos + 3 * env->ee_site_id());
  const Eigen::Vector3d cube0 = env->GetState().objects[0].pos_w;
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(env->data()->qpos, 7);  // arm joints are qpos 0..6
  q[0] += 0.4;
  env->TeleportArm(q, 0);
  const Eigen::Vector3d ee1 = Eigen::Map<const Eigen::Vector3d>(env->data()->site_xpos + 3 * env->ee_site_id());
  const Eigen::Vector3d cube1 = env->GetState().objects[0].pos_w;
  EXPECT_GT((ee1 - ee0).norm(), 0.1);
  EXPECT_NEAR((cube1 - ee1).norm(), (cube0 - ee0).norm(), 1e-9);
  q[0] -= 0.2;
  env->TeleportArm(q);  // without a held object the cube stays
  EXPECT_NEAR((env->GetState().objects[0].pos_w - cube1).norm(), 0.0, 1e-12);
  EXPECT_THROW(env->TeleportArm(q, 5), std::invalid_argument);
}

TEST(MujocoEnv, UnstableSimulationTerminatesWithError) {
  auto env = MakeEnv();
  env->Reset(0);
  // Corrupt the state the way a blow-up would: a huge velocity on the cube.
  mjData* d = const_cast<mjData*>(env->data());
  d->qvel[env->model()->nv - 1] = 1e12;
  const StepResult r = env->Step(Zero7());
  EXPECT_TRUE(r.terminated);
  EXPECT_NE(r.error.find("simulation unstable"), std::string::npos) << r.error;
  EXPECT_GT(env->sim_warnings(), 0);
  EXPECT_TRUE(env->Step(Zero7()).terminated);  // stays terminated until Reset
  EXPECT_FALSE(env->Reset(0).joint_pos.hasNaN());
  EXPECT_FALSE(env->Step(Zero7()).terminated);
}

}  // namespace
}  // namespace envs

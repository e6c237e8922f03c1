// The Env API is robot-agnostic: the same checks on the core task with each robot description, the torque-driven
// Panda (OSC pose) and the mocap-driven free hand (mocap pose): what RobotInfo reports, IK to poses from forward
// kinematics, rendering with the robot and the wrist camera, a scripted reach, teleporting, determinism.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "envs/core/ik.h"
#include "envs/core/mujoco_env.h"
#include "envs/core/robot.h"
#include "envs/core/table_cube_task.h"

namespace envs {
namespace {

struct RobotCase {
  const char* robot;
  int arm_dof;
  const char* controller;
};
void PrintTo(const RobotCase& c, std::ostream* os) { *os << c.robot; }

class RobotsTest : public ::testing::TestWithParam<RobotCase> {
 protected:
  void SetUp() override {
    env_ = MakeMujocoEnv(MakeTableCubeTask(GetParam().robot));
    reset_ = env_->Reset(0);
  }
  Eigen::Vector3d Site() const { return Eigen::Map<const Eigen::Vector3d>(env_->data()->site_xpos + 3 * env_->ee_site_id()); }
  // Drives the end-effector site toward `target` with the orientation held: a = (target - ee) / 5 cm, clipped.
  StepResult ReachStep(const Eigen::Vector3d& target, double gripper) {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(env_->task().action_dim);
    a.head<3>() = ((target - Site()) / 0.05).cwiseMax(-1.0).cwiseMin(1.0);
    a[a.size() - 1] = gripper;
    return env_->Step(a);
  }
  std::unique_ptr<Env> env_;
  Obs reset_;
};

TEST_P(RobotsTest, RobotInfoDescribesTheArmTheGripperAndTheCameras) {
  const RobotInfo& r = env_->robot();
  EXPECT_EQ(r.name, GetParam().robot);
  EXPECT_EQ(r.controller, GetParam().controller);
  EXPECT_EQ(r.arm_dof(), GetParam().arm_dof);
  EXPECT_EQ(static_cast<int>(r.arm_dof_adr.size()), r.arm_dof());
  EXPECT_EQ(reset_.joint_pos.size(), r.arm_dof());
  EXPECT_EQ(env_->task().action_dim, 7);  // both: a 6-D pose delta + gripper
  for (int i = 0; i < r.arm_dof(); ++i) {
    EXPECT_LT(r.arm_lower[i], r.arm_upper[i]);
    EXPECT_GE(reset_.joint_pos[i], r.arm_lower[i]);
    EXPECT_LE(reset_.joint_pos[i], r.arm_upper[i]);
  }
  EXPECT_NEAR(reset_.gripper_opening, r.left_finger_open - r.right_finger_open, 1e-9);
  EXPECT_EQ(r.left_pad_geoms.size(), 1u);
  EXPECT_FALSE(r.palm_geoms.empty());
  EXPECT_EQ(std::count(env_->task().cameras.begin(), env_->task().cameras.end(), r.wrist_camera), 1);
  EXPECT_EQ(r.mocap_body_id >= 0, std::string(GetParam().controller).rfind("mocap", 0) == 0);
  // Both start with the grip site about where robosuite's Panda has it, pointing down (the Panda leans ~10 deg).
  EXPECT_NEAR(reset_.ee_pos_w.x(), -0.10, 0.03);
  EXPECT_NEAR(reset_.ee_pos_w.z(), 1.01, 0.03);
  EXPECT_LT((reset_.ee_quat_w.toRotationMatrix().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0.25);
  EXPECT_NEAR(r.base_pos_w.z(), GetParam().arm_dof == 7 ? 0.912 : 1.01, 1e-12);
}

TEST_P(RobotsTest, JointTargetsOnlyWhereOffered) {
  const bool offered = env_->robot().offers("joint_target");
  EXPECT_EQ(offered, std::string(GetParam().robot) == "panda");
  if (!offered) {
    EXPECT_THROW(env_->StepJointTarget(reset_.joint_pos, 0.0), std::logic_error);
    return;
  }
  Eigen::VectorXd q = reset_.joint_pos;
  q[0] += 0.1;
  StepResult r;
  for (int t = 0; t < 10; ++t) r = env_->StepJointTarget(q, -1.0);
  EXPECT_NEAR(r.obs.joint_pos[0], q[0], 0.01);
}

TEST_P(RobotsTest, IkReachesPosesFromForwardKinematics) {
  IkSolver solver(*env_);
  const RobotInfo& r = env_->robot();
  Rng rng(4);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd q_goal = reset_.joint_pos;
    for (int i = 0; i < q_goal.size(); ++i) q_goal[i] = std::clamp(q_goal[i] + u(rng), r.arm_lower[i], r.arm_upper[i]);
    const Eigen::Isometry3d goal = solver.SitePose(q_goal, env_->data());
    const IkResult ik = solver.Solve({goal.translation(), Eigen::Quaterniond(goal.linear())}, reset_.joint_pos,
                                     env_->data(), &rng);
    ASSERT_EQ(ik.status, IkStatus::kSuccess) << "target " << k << ": " << ik.pos_error << " m, " << ik.rot_error;
    env_->TeleportArm(ik.q);
    EXPECT_LT((Site() - goal.translation()).norm(), 1e-3) << "target " << k;
  }
}

TEST_P(RobotsTest, RenderShowsTheRobotAndTheWristCameraSeesTheCube) {
  const Frame agent = env_->Render({"agentview", 64, 64, true, true, true});
  EXPECT_GT(std::count(agent.seg.begin(), agent.seg.end(), kSegRobot), 20);
  const Frame wrist = env_->Render({env_->robot().wrist_camera, 64, 64, true, true, true});
  EXPECT_GT(std::count(wrist.seg.begin(), wrist.seg.end(), 0), 20);  // object 0: the cube, below the hand
  EXPECT_TRUE(std::all_of(wrist.depth_m.begin(), wrist.depth_m.end(), [](float z) { return std::isfinite(z) && z > 0; }));
}

// Reach above the cube, go down, close, lift: the task's success test, through Step() alone.
TEST_P(RobotsTest, ScriptedReachGraspsAndLiftsTheCube) {
  const Eigen::Vector3d cube = env_->GetState().objects[0].pos_w;
  struct Leg {
    Eigen::Vector3d target;
    double gripper;
    int steps;
  };
  const Leg legs[] = {{cube + Eigen::Vector3d(0, 0, 0.08), -1, 25},
                      {cube, -1, 20},
                      {cube, 1, 10},
                      {cube + Eigen::Vector3d(0, 0, 0.12), 1, 25}};
  bool success = false;
  for (const Leg& leg : legs) {
    for (int t = 0; t < leg.steps; ++t) success = ReachStep(leg.target, leg.gripper).success || success;
    if (leg.gripper < 0) {
      EXPECT_LT((Site() - leg.target).norm(), 0.01) << "reach to " << leg.target.transpose();
    }
  }
  EXPECT_TRUE(env_->IsGrasped(0));
  EXPECT_TRUE(success);
  EXPECT_EQ(env_->sim_warnings(), 0);
}

TEST_P(RobotsTest, TeleportedArmStaysWhereItWasPut) {
  IkSolver solver(*env_);
  Rng rng(1);
  const Eigen::Vector3d target = reset_.ee_pos_w + Eigen::Vector3d(0.06, 0.05, -0.08);
  const IkResult ik = solver.Solve({target, reset_.ee_quat_w}, reset_.joint_pos, env_->data(), &rng);
  ASSERT_TRUE(ik);
  env_->TeleportArm(ik.q);
  for (int t = 0; t < 5; ++t) ReachStep(Site(), -1);  // zero motion commands
  EXPECT_LT((Site() - target).norm(), 0.005);
}

TEST_P(RobotsTest, SameSeedSameTrajectory) {
  auto run = [&](uint64_t seed) {
    auto env = MakeMujocoEnv(MakeTableCubeTask(GetParam().robot));
    env->Reset(seed);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> trace;
    for (int t = 0; t < 10; ++t) {
      Eigen::VectorXd a(env->task().action_dim);
      for (int i = 0; i < a.size(); ++i) a[i] = u(rng);
      const StepResult r = env->Step(a);
      trace.insert(trace.end(), r.obs.joint_pos.data(), r.obs.joint_pos.data() + r.obs.joint_pos.size());
    }
    return trace;
  };
  EXPECT_EQ(run(2), run(2));
  EXPECT_NE(run(2), run(3));
}

INSTANTIATE_TEST_SUITE_P(BothRobots, RobotsTest,
                         ::testing::Values(RobotCase{"panda", 7, "osc_pose"}, RobotCase{"free_hand", 6, "mocap_pose"}),
                         [](const ::testing::TestParamInfo<RobotCase>& info) {
                           return std::string(info.param.robot) == "panda" ? "Panda" : "FreeHand";
                         });

TEST(Robots, RegistryNamesEveryRobotAndRejectsOthers) {
  EXPECT_EQ(RobotNames(), (std::vector<std::string>{"free_hand", "panda", "sawyer"}));
  EXPECT_THROW(MakeRobot("ur5"), std::invalid_argument);
  EXPECT_THROW(MakeTableCubeTask("ur5"), std::invalid_argument);
  EXPECT_EQ(ControllerFromString("mocap_xyz"), ControllerKind::kMocapPosition);
  EXPECT_THROW(ControllerFromString("osc"), std::invalid_argument);
}

}  // namespace
}  // namespace envs

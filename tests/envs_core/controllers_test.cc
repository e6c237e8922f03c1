// Controllers on assembled core models, below the Env: the dynamic-size OSC computes what the Panda's fixed-size
// one does; the mocap controller re-bases on the hand or accumulates on the mocap; robots and controllers a task
// names are checked when the Env is built.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "envs/core/arm_dynamics.h"
#include "envs/core/controllers.h"
#include "envs/core/model_builder.h"
#include "envs/core/mujoco_env.h"
#include "envs/core/mujoco_util.h"
#include "envs/core/robot.h"
#include "envs/core/table_cube_task.h"

namespace envs {
namespace {

// A compiled core model of `robot` with its data at the reset joints.
struct Scene {
  explicit Scene(const std::string& robot_name) : robot(MakeRobot(robot_name)) {
    const auto task = MakeTableCubeTask(robot_name);
    model = CompileMjcf(AssembleMjcf(*task, *robot, "scene"), "controllers_test");
    data = DataPtr(mj_makeData(model.get()));
    arm = ResolveArm(model.get(), robot->spec());
    for (int i = 0; i < arm.dof(); ++i) data->qpos[arm.qpos_adr[i]] = robot->spec().init_qpos[i];
    mj_forward(model.get(), data.get());
  }
  std::unique_ptr<Robot> robot;
  ModelPtr model;
  DataPtr data;
  ArmIndex arm;
};

TEST(OscPose, DynamicSizeArithmeticMatchesTheFixedSizeOne) {
  Scene scene("panda");
  const mjModel* m = scene.model.get();
  mjData* d = scene.data.get();
  auto fixed = MakeOscPoseController(scene.arm, OscConfig{});
  auto dynamic = MakeOscPoseController(scene.arm, OscConfig{}, /*dynamic_size=*/true);
  fixed->Reset(d);
  dynamic->Reset(d);
  Vec6 a;
  a << 0.6, -0.3, 0.8, 0.2, -0.5, 0.4;
  fixed->SetAction(m, d, a);
  dynamic->SetAction(m, d, a);
  for (int k = 0; k < 50; ++k) {
    mj_step1(m, d);
    fixed->ApplySubstep(m, d);
    Eigen::VectorXd tau_fixed(7), tau_dynamic(7);
    for (int i = 0; i < 7; ++i) tau_fixed[i] = d->ctrl[scene.arm.motor_id[i]];
    dynamic->ApplySubstep(m, d);
    for (int i = 0; i < 7; ++i) tau_dynamic[i] = d->ctrl[scene.arm.motor_id[i]];
    ASSERT_LT((tau_fixed - tau_dynamic).cwiseAbs().maxCoeff(), 1e-9 * (1 + tau_fixed.norm())) << "substep " << k;
    mj_step2(m, d);
  }
}

TEST(OscPose, NeedsMotorsOnTheArm) {
  Scene scene("free_hand");
  EXPECT_THROW(MakeOscPoseController(scene.arm, OscConfig{}), std::invalid_argument);
  EXPECT_THROW(MakeJointTargetController(scene.arm, JointTargetConfig{}), std::invalid_argument);
}

TEST(Mocap, FromHandRebasesWhileFromMocapAccumulates) {
  Scene scene("free_hand");
  const mjModel* m = scene.model.get();
  mjData* d = scene.data.get();
  // mj_forward left the mocap at the model's pose, which is the hand's at zero joints.
  const Eigen::Vector3d hand = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * scene.arm.hand_body);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(3);
  a[0] = 1.0;
  MocapConfig rebase = scene.robot->spec().mocap;
  auto from_hand = MakeMocapController(scene.arm, rebase, false, hand);
  from_hand->SetAction(m, d, a);
  from_hand->SetAction(m, d, a);
  EXPECT_NEAR(d->mocap_pos[3 * scene.arm.mocap_id], hand.x() + rebase.max_delta_pos, 1e-12);
  MocapConfig accumulate = rebase;
  accumulate.from_hand = false;
  auto from_mocap = MakeMocapController(scene.arm, accumulate, false, hand);
  from_mocap->SetAction(m, d, a);
  from_mocap->SetAction(m, d, a);
  EXPECT_NEAR(d->mocap_pos[3 * scene.arm.mocap_id], hand.x() + 3 * rebase.max_delta_pos, 1e-12);
  // Clipped to the workspace box around the base.
  for (int k = 0; k < 40; ++k) from_mocap->SetAction(m, d, a);
  EXPECT_NEAR(d->mocap_pos[3 * scene.arm.mocap_id], hand.x() + accumulate.workspace_hi.x(), 1e-12);
}

// A task that names its own robot and controller around the core task.
class PlacedTask final : public Task {
 public:
  PlacedTask(const std::string& robot, const std::string& controller)
      : inner_(MakeTableCubeTask(robot == "free_hand" ? robot : "panda")) {
    placement_ = inner_->Placement();
    placement_.robot = robot;
    placement_.controller = controller;
  }
  TaskInfo Info() const override { return inner_->Info(); }
  std::string SceneXml() const override { return inner_->SceneXml(); }
  RobotPlacement Placement() const override { return placement_; }
  void Bind(const mjModel* m, TaskInfo* info) override { inner_->Bind(m, info); }
  void InitializeEpisode(const mjModel* m, mjData* d, Rng* rng) override { inner_->InitializeEpisode(m, d, rng); }
  double Reward(const mjModel* m, const mjData* d) const override { return inner_->Reward(m, d); }
  bool Success(const mjModel* m, const mjData* d) const override { return inner_->Success(m, d); }

 private:
  std::unique_ptr<Task> inner_;
  RobotPlacement placement_;
};

TEST(TaskRobot, UnknownRobotsAndControllersAreErrorsNamingTheTask) {
  try {
    MakeMujocoEnv(std::make_unique<PlacedTask>("ur5", ""));
    FAIL() << "unknown robot accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("task 'Core-TableCube': unknown robot 'ur5' (known: free_hand, panda, sawyer)"),
              std::string::npos) << e.what();
  }
  try {
    MakeMujocoEnv(std::make_unique<PlacedTask>("panda", "mocap_pose"));
    FAIL() << "a controller the Panda does not offer accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot 'panda' has no controller 'mocap_pose' (offered: osc_pose)"),
              std::string::npos) << e.what();
  }
}

TEST(TaskRobot, FreeHandWithPositionControlKeepsItsOrientation) {
  auto env = MakeMujocoEnv(std::make_unique<PlacedTask>("free_hand", "mocap_xyz"));
  EXPECT_EQ(env->task().action_dim, 4);
  EXPECT_EQ(env->robot().controller, "mocap_xyz");
  const Obs start = env->Reset(1);
  StepResult r;
  for (int t = 0; t < 10; ++t) r = env->Step(Eigen::Vector4d(0.4, -0.4, -0.6, -1));
  EXPECT_GT((r.obs.ee_pos_w - start.ee_pos_w).norm(), 0.1);
  EXPECT_LT(r.obs.ee_quat_w.angularDistance(start.ee_quat_w), 0.02);
}

}  // namespace
}  // namespace envs

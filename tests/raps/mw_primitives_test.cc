// Each Meta-World primitive moves the end effector as specified, on the real MW-BinPick env through the Executor
// (the Sawyer's 4-D mocap action; Meta-World's frame: left is -x, forward is +y).
#include <gtest/gtest.h>

#include "envs/registry.h"
#include "methods/raps/executor.h"
#include "tests/raps/raps_test_util.h"

namespace methods::raps {
namespace {

constexpr double kTol = 0.01;  // the tolerance for a primitive's displacement, m

class MetaWorldPrimitives : public ::testing::Test {
 protected:
  void SetUp() override {
    env_ = envs::MakeEnv("MW-BinPick");
    exec_ = std::make_unique<Executor>(*env_, MetaWorldLibrary());
    exec_->Reset(env_->Reset(3));
  }
  PrimitiveResult Run(const std::string& name, std::vector<double> args) {
    const testing::Call c = testing::MakeCall(name, std::move(args), MetaWorldLibrary());
    return exec_->Run(c.primitive, c.args);
  }
  Eigen::Vector3d Ee() const { return exec_->obs().ee_pos_w; }
  double Opening() const { return exec_->obs().gripper_opening; }
  Eigen::Vector3d Cube() const { return env_->GetState().objects[0].pos_w; }

  std::unique_ptr<envs::Env> env_;
  std::unique_ptr<Executor> exec_;
};

TEST_F(MetaWorldPrimitives, LiftRaisesByZ) {
  const Eigen::Vector3d start = Ee();
  const PrimitiveResult r = Run("lift", {0.1});
  EXPECT_NEAR(Ee().z() - start.z(), 0.1, kTol);
  EXPECT_LT((Ee() - start).head<2>().norm(), kTol);
  EXPECT_GT(r.env_steps, 0);
  EXPECT_LE(r.env_steps, MetaWorldLibrary().caps.goto_steps);
}

TEST_F(MetaWorldPrimitives, AxisMovesGoWhereTheirNamesSay) {
  struct Case {
    const char* name;
    Eigen::Vector3d dir;
  };
  for (const Case& c : {Case{"drop", -Eigen::Vector3d::UnitZ()}, Case{"move_left", -Eigen::Vector3d::UnitX()},
                        Case{"move_right", Eigen::Vector3d::UnitX()}, Case{"move_forward", Eigen::Vector3d::UnitY()},
                        Case{"move_backward", -Eigen::Vector3d::UnitY()}}) {
    const Eigen::Vector3d start = Ee();
    Run(c.name, {0.06});
    EXPECT_LT((Ee() - (start + 0.06 * c.dir)).norm(), kTol) << c.name << " moved " << (Ee() - start).transpose();
  }
}

TEST_F(MetaWorldPrimitives, DistancesAreOneSided) {
  for (const char* name : {"lift", "drop", "move_left", "move_right", "move_forward", "move_backward"}) {
    const Eigen::Vector3d start = Ee();
    Run(name, {-0.1});
    EXPECT_LT((Ee() - start).norm(), 0.005) << name << " moved backwards on a negative distance";
  }
}

TEST_F(MetaWorldPrimitives, MoveDeltaGoesToTheOffset) {
  const Eigen::Vector3d start = Ee();
  const Eigen::Vector3d d(0.05, -0.04, -0.08);
  Run("move_delta_ee_pose", {d.x(), d.y(), d.z()});
  EXPECT_LT((Ee() - (start + d)).norm(), kTol) << (Ee() - start).transpose();
}

TEST_F(MetaWorldPrimitives, TargetsAreClippedToTheWorkspace) {
  Run("lift", {1.0});
  EXPECT_NEAR(Ee().z(), MetaWorldLibrary().workspace.high.z(), kTol);
}

TEST_F(MetaWorldPrimitives, GripperPrimitivesOpenAndClose) {
  Run("open_gripper", {});
  const double open = Opening();
  EXPECT_GT(open, 0.06);
  const PrimitiveResult closed = Run("close_gripper", {});
  EXPECT_LT(Opening(), open - 0.03);
  EXPECT_EQ(closed.env_steps, MetaWorldLibrary().caps.close_steps);
}

// RAPS's grasp flag: move_delta_ee_pose keeps the gripper as it is, lift (like every axis move) closes it.
TEST_F(MetaWorldPrimitives, MoveDeltaKeepsTheGripperTheAxisMovesCloseIt) {
  Run("open_gripper", {});
  const double open = Opening();
  Run("move_delta_ee_pose", {0.03, 0.0, 0.0});
  EXPECT_NEAR(Opening(), open, 0.005) << "move_delta_ee_pose closed an open gripper";
  Run("lift", {0.03});
  EXPECT_LT(Opening(), open - 0.03) << "lift did not close the gripper";
  Run("move_delta_ee_pose", {-0.03, 0.0, 0.0});
  EXPECT_LT(Opening(), open - 0.03) << "move_delta_ee_pose opened a closed gripper";
}

// top_x_y_grasp: open, move y, move x, move z (signed: negative descends), close; on the cube the claws hold it.
TEST_F(MetaWorldPrimitives, TopXYGraspMovesYThenXThenZAndClosesOnTheCube) {
  Run("close_gripper", {});
  const Eigen::Vector3d cube = Cube();
  const Eigen::Vector3d d = cube - Ee();
  const PrimitiveResult r = Run("top_x_y_grasp", {d.x(), d.y(), d.z()});
  EXPECT_LT((Ee() - cube).norm(), kTol) << (Ee() - cube).transpose();
  EXPECT_TRUE(env_->IsGrasped(0)) << "both claws should touch the cube after top_x_y_grasp";
  const StepCaps& caps = MetaWorldLibrary().caps;
  EXPECT_GE(r.env_steps, caps.open_steps + caps.close_steps);
  EXPECT_LE(r.env_steps, caps.open_steps + 3 * caps.goto_steps + caps.close_steps);
  Run("lift", {0.1});
  EXPECT_GT(Cube().z(), cube.z() + 0.08) << "the cube should rise with the hand";
}

}  // namespace
}  // namespace methods::raps

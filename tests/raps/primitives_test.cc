// Each robosuite primitive moves the end effector as specified, on the real RS-Lift env through the Executor.
#include <gtest/gtest.h>

#include "envs/registry.h"
#include "methods/raps/executor.h"
#include "tests/raps/raps_test_util.h"

namespace methods::raps {
namespace {

using testing::MakeCall;

constexpr double kTol = 0.01;  // the tolerance for a primitive's displacement, m

class LiftPrimitives : public ::testing::Test {
 protected:
  void SetUp() override {
    env_ = envs::MakeEnv("RS-Lift");
    exec_ = std::make_unique<Executor>(*env_, RobosuiteLibrary());
    exec_->Reset(env_->Reset(3));
  }
  PrimitiveResult Run(const std::string& name, std::vector<double> args) {
    const testing::Call c = MakeCall(name, std::move(args));
    return exec_->Run(c.primitive, c.args);
  }
  Eigen::Vector3d Ee() const { return exec_->obs().ee_pos_w; }
  Eigen::Vector3d Cube() const { return env_->GetState().objects[0].pos_w; }

  std::unique_ptr<envs::Env> env_;
  std::unique_ptr<Executor> exec_;
};

TEST_F(LiftPrimitives, LiftRaisesByZ) {
  const Eigen::Vector3d start = Ee();
  const PrimitiveResult r = Run("lift", {0.1});
  EXPECT_NEAR(Ee().z() - start.z(), 0.1, kTol);
  EXPECT_LT((Ee() - start).head<2>().norm(), kTol);
  EXPECT_GT(r.env_steps, 0);
  EXPECT_LE(r.env_steps, RobosuiteLibrary().caps.goto_steps);
}

TEST_F(LiftPrimitives, AxisMovesGoWhereTheirNamesSay) {
  struct Case {
    const char* name;
    Eigen::Vector3d dir;
  };
  // robosuite's names: left = -y, right = +y, forward = +x, backward = -x, drop = -z.
  for (const Case& c : {Case{"drop", -Eigen::Vector3d::UnitZ()}, Case{"move_left", -Eigen::Vector3d::UnitY()},
                        Case{"move_right", Eigen::Vector3d::UnitY()}, Case{"move_forward", Eigen::Vector3d::UnitX()},
                        Case{"move_backward", -Eigen::Vector3d::UnitX()}}) {
    const Eigen::Vector3d start = Ee();
    Run(c.name, {0.06});
    EXPECT_LT((Ee() - (start + 0.06 * c.dir)).norm(), kTol) << c.name << " moved " << (Ee() - start).transpose();
  }
}

TEST_F(LiftPrimitives, DistancesAreOneSided) {
  for (const char* name : {"lift", "drop", "move_left", "move_right", "move_forward", "move_backward"}) {
    const Eigen::Vector3d start = Ee();
    Run(name, {-0.1});
    EXPECT_LT((Ee() - start).norm(), 0.005) << name << " moved backwards on a negative distance";
  }
}

TEST_F(LiftPrimitives, MoveDeltaGoesToTheOffset) {
  const Eigen::Vector3d start = Ee();
  const Eigen::Vector3d d(0.05, -0.04, -0.08);
  Run("move_delta_ee_pose", {d.x(), d.y(), d.z()});
  EXPECT_LT((Ee() - (start + d)).norm(), kTol) << (Ee() - start).transpose();
}

TEST_F(LiftPrimitives, TargetsAreClippedToTheWorkspace) {
  Run("lift", {1.0});
  EXPECT_NEAR(Ee().z(), RobosuiteLibrary().workspace.high.z(), kTol);
}

TEST_F(LiftPrimitives, GripperPrimitivesOpenAndClose) {
  Run("open_gripper", {});
  const double open = exec_->obs().gripper_opening;
  EXPECT_GT(open, 0.07);
  Run("close_gripper", {});
  EXPECT_LT(exec_->obs().gripper_opening, open - 0.03);
}

TEST_F(LiftPrimitives, TopGraspDescendsByAbsZAndClosesOnTheCube) {
  const Eigen::Vector3d cube = Cube();
  Run("move_delta_ee_pose", {cube.x() - Ee().x(), cube.y() - Ee().y(), cube.z() + 0.08 - Ee().z()});
  Run("open_gripper", {});
  const double above = Ee().z();
  // A negative z descends too: top_grasp takes |z|.
  Run("top_grasp", {-(above - cube.z())});
  EXPECT_NEAR(Ee().z(), cube.z(), kTol);
  EXPECT_TRUE(env_->IsGrasped(0)) << "both finger pads should touch the cube after top_grasp";
  const PrimitiveResult lifted = Run("lift", {0.15});
  EXPECT_TRUE(lifted.success);
  EXPECT_GT(Cube().z(), cube.z() + 0.1);
}

}  // namespace
}  // namespace methods::raps

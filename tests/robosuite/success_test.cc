// Success tests of every robosuite family at hand-set states (envs/robosuite/README.md): objects put by qpos into the
// right compartment, a wrong one, on and beside the pegs, the door below and above its threshold.
#include <gtest/gtest.h>

#include "tests/robosuite/rs_test_scene.h"

namespace envs::robosuite::testing {
namespace {

using B = BinsGeometry;
using P = PegsGeometry;

const Eigen::Vector3d kHandAway(-0.3, 0, 1.4);

Eigen::Vector3d CompartmentCenter(int id, double z) {
  return {B::kCompX[id] + B::kCompSizeX / 2, B::kCompY[id] + B::kCompSizeY / 2, z};
}

TEST(LiftSuccess, CubeAboveFourCentimetresSucceeds) {
  TestScene s("RS-Lift");
  s.Reset(1);
  s.MoveHand(kHandAway);
  s.SetObject("cube_joint", {0, 0, 0.839});
  s.Forward();
  EXPECT_FALSE(s.Success());
  s.SetObject("cube_joint", {0, 0, 0.841});
  s.Forward();
  EXPECT_TRUE(s.Success());
}

TEST(DoorSuccess, HingeAngleThresholdIsPointThree) {
  TestScene s("RS-Door");
  s.Reset(1);
  s.SetJoint("door_hinge", 0.29);
  s.Forward();
  EXPECT_FALSE(s.Success());
  s.SetJoint("door_hinge", 0.31);
  s.Forward();
  EXPECT_TRUE(s.Success());
}

TEST(PickPlaceSuccess, CanOnlyCountsInCompartmentFourWithGripperAway) {
  TestScene s("RS-Can");
  s.Reset(2);
  s.MoveHand(kHandAway);
  for (int id = 0; id < 4; ++id) {
    s.SetObject("can_joint", CompartmentCenter(id, 0.861));
    s.Forward();
    EXPECT_EQ(s.Success(), id == 3) << "compartment " << id;
  }
  // Held right above its resting place: the gripper is not away.
  s.MoveHand(CompartmentCenter(3, 0.861) + Eigen::Vector3d(0, 0, 0.04));
  s.Forward();
  EXPECT_FALSE(s.Success());
  s.MoveHand(CompartmentCenter(3, 0.861) + Eigen::Vector3d(0, 0, 0.045));
  s.Forward();
  EXPECT_TRUE(s.Success());
}

TEST(PickPlaceSuccess, InBinTestUsesTheOriginBoxAndTheZRange) {
  TestScene s("RS-Milk");
  s.Reset(3);
  s.MoveHand(kHandAway);
  const double x0 = B::kCompX[0], y0 = B::kCompY[0];
  struct Case {
    Eigen::Vector3d p;
    bool in;
  };
  const Case cases[] = {{{x0 + 0.001, y0 + 0.001, 0.85}, true},  {{x0 - 0.001, y0 + 0.1, 0.85}, false},
                        {{x0 + 0.194, y0 + 0.244, 0.85}, true},  {{x0 + 0.196, y0 + 0.1, 0.85}, false},
                        {{x0 + 0.1, y0 + 0.246, 0.85}, false},   {{x0 + 0.1, y0 + 0.1, 0.899}, true},
                        {{x0 + 0.1, y0 + 0.1, 0.901}, false},    {{x0 + 0.1, y0 + 0.1, 0.799}, false}};
  for (const Case& c : cases) {
    s.SetObject("milk_joint", c.p);
    s.Forward();
    EXPECT_EQ(s.Success(), c.in) << c.p.transpose();
  }
}

TEST(PickPlaceSuccess, EachSingleObjectHasItsDefaultCompartment) {
  const std::pair<const char*, const PickObjectSpec*> tasks[] = {
      {"RS-Milk", &kMilk}, {"RS-Bread", &kBread}, {"RS-Cereal", &kCereal}, {"RS-Can", &kCan}};
  for (const auto& [task, object] : tasks) {
    TestScene s(task);
    s.Reset(4);
    s.MoveHand(kHandAway);
    for (int id = 0; id < 4; ++id) {
      s.SetObject(std::string(object->name) + "_joint", CompartmentCenter(id, 0.85));
      s.Forward();
      EXPECT_EQ(s.Success(), id == object->default_bin) << task << " compartment " << id;
    }
  }
}

TEST(PickPlaceSuccess, TwoObjectTasksNeedBothInTheirBins) {
  struct Case {
    const char* task;
    const char* first;   // goes to compartment 0
    const char* second;  // goes to compartment 1
  };
  for (const Case& c : {Case{"RS-CanBread", "bread_joint", "can_joint"}, Case{"RS-CerealMilk", "milk_joint", "cereal_joint"}}) {
    TestScene s(c.task);
    s.Reset(5);
    s.MoveHand(kHandAway);
    s.Forward();
    EXPECT_FALSE(s.Success()) << c.task;
    s.SetObject(c.first, CompartmentCenter(0, 0.86));
    s.Forward();
    EXPECT_FALSE(s.Success()) << c.task << ": one object placed";
    s.SetObject(c.second, CompartmentCenter(1, 0.86));
    s.Forward();
    EXPECT_TRUE(s.Success()) << c.task;
    s.SetObject(c.first, CompartmentCenter(1, 0.86) + Eigen::Vector3d(0.05, 0.05, 0));
    s.SetObject(c.second, CompartmentCenter(0, 0.86));
    s.Forward();
    EXPECT_FALSE(s.Success()) << c.task << ": swapped";
  }
}

TEST(NutSuccess, NutOnItsPegBelowTheTopAndReleased) {
  struct Case {
    const char* task;
    const char* joint;
    double peg_x, peg_y, other_peg_y;
  };
  for (const Case& c : {Case{"RS-NutSquare", "square_nut_joint", P::kSquarePegX, P::kSquarePegY, P::kRoundPegY},
                        Case{"RS-NutRound", "round_nut_joint", P::kRoundPegX, P::kRoundPegY, P::kSquarePegY}}) {
    TestScene s(c.task);
    s.Reset(6);
    s.MoveHand(kHandAway);
    auto success_at = [&](double x, double y, double z) {
      s.SetObject(c.joint, {x, y, z});
      s.Forward();
      return s.Success();
    };
    EXPECT_TRUE(success_at(c.peg_x, c.peg_y, 0.83)) << c.task << ": on the peg";
    EXPECT_TRUE(success_at(c.peg_x + 0.029, c.peg_y - 0.029, 0.869)) << c.task << ": at the tolerance";
    EXPECT_FALSE(success_at(c.peg_x + 0.031, c.peg_y, 0.83)) << c.task << ": beside the peg";
    EXPECT_FALSE(success_at(c.peg_x, c.peg_y + 0.031, 0.83)) << c.task << ": beside the peg";
    EXPECT_FALSE(success_at(c.peg_x, c.peg_y, 0.871)) << c.task << ": above the peg";
    EXPECT_FALSE(success_at(c.peg_x, c.other_peg_y, 0.83)) << c.task << ": on the other peg";
    s.MoveHand({c.peg_x, c.peg_y, 0.86});
    EXPECT_FALSE(success_at(c.peg_x, c.peg_y, 0.83)) << c.task << ": still held";
  }
}

TEST(NutSuccess, NutAssemblyNeedsBothNuts) {
  TestScene s("RS-NutAssembly");
  s.Reset(7);
  s.MoveHand(kHandAway);
  s.SetObject("square_nut_joint", {P::kSquarePegX, P::kSquarePegY, 0.83});
  s.Forward();
  EXPECT_FALSE(s.Success());
  s.SetObject("round_nut_joint", {P::kRoundPegX, P::kRoundPegY, 0.83});
  s.Forward();
  EXPECT_TRUE(s.Success());
  s.SetObject("square_nut_joint", {P::kRoundPegX, P::kRoundPegY, 0.85});
  s.SetObject("round_nut_joint", {P::kSquarePegX, P::kSquarePegY, 0.83});
  s.Forward();
  EXPECT_FALSE(s.Success()) << "swapped pegs";
}

TEST(Reset, SuccessIsFalseAtResetForEveryTaskOver50Seeds) {
  for (const std::string& name : RobosuiteTaskNames()) {
    TestScene s(name);
    for (uint64_t seed = 0; seed < 50; ++seed) {
      s.Reset(seed);
      EXPECT_FALSE(s.Success()) << name << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace envs::robosuite::testing

// Physical soundness of the scenes without the robot: the door stays latched until the latch is turned past
// the hook, and reset states are at rest (objects settle where they were put, nothing explodes).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/robosuite/rs_test_scene.h"

namespace envs::robosuite::testing {
namespace {

// Pulls the door open with `pull` N m on the hinge for 1 s while the latch is held (kinematically) at `latch` rad.
double HingeAfterPull(double latch, double pull) {
  TestScene s("RS-Door");
  s.Reset(3);
  const mjModel* m = s.model();
  const int hinge = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "door_hinge")];
  const int latch_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "door_latch")];
  const int latch_q = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "door_latch")];
  for (int i = 0; i < 500; ++i) {
    mjData* d = s.data();
    d->qfrc_applied[hinge] = pull;
    d->qpos[latch_q] = latch;
    d->qvel[latch_dof] = 0;
    s.Step(1);
  }
  return s.JointValue("door_hinge");
}

TEST(DoorPhysics, LatchedDoorStaysShutWhenPulled) {
  EXPECT_LT(HingeAfterPull(0.0, 5.0), 0.05);
  EXPECT_LT(HingeAfterPull(0.8, 5.0), 0.05) << "latch half turned: the hook still catches the post";
  EXPECT_LT(HingeAfterPull(-0.8, 5.0), 0.05);
}

TEST(DoorPhysics, TurnedLatchLetsTheDoorOpenPastTheThreshold) {
  EXPECT_GT(HingeAfterPull(1.35, 5.0), 0.3);
  EXPECT_GT(HingeAfterPull(-1.35, 5.0), 0.3);
}

TEST(DoorPhysics, LatchSpringsBackWhenReleased) {
  TestScene s("RS-Door");
  s.Reset(3);
  s.SetJoint("door_latch", 1.0);
  s.Step(1500);
  EXPECT_LT(std::abs(s.JointValue("door_latch")), 0.2);
}

TEST(ResetPhysics, ObjectsRestWhereTheResetPutThem) {
  for (const std::string& name : RobosuiteTaskNames()) {
    if (name == "RS-Door") continue;
    TestScene s(name);
    for (uint64_t seed = 0; seed < 3; ++seed) {
      s.Reset(seed);
      std::vector<Eigen::Vector3d> start;
      for (const ObjectInfo& o : s.info().objects) start.push_back(s.Body(o.name));
      s.Step(500);
      for (size_t i = 0; i < s.info().objects.size(); ++i) {
        const ObjectInfo& o = s.info().objects[i];
        if (!o.movable) continue;
        const Eigen::Vector3d p = s.Body(o.name);
        ASSERT_TRUE(p.allFinite()) << name << " " << o.name;
        EXPECT_LT((p - start[i]).head<2>().norm(), 0.02) << name << " seed " << seed << " " << o.name << " drifted";
        EXPECT_LT(p.z(), start[i].z() + 0.005) << name << " seed " << seed << " " << o.name << " jumped";
        EXPECT_LT(s.data()->qvel[s.model()->jnt_dofadr[s.model()->body_jntadr[o.body_id]]], 0.05)
            << name << " " << o.name << " still moving";
      }
      EXPECT_FALSE(s.Success()) << name << " seed " << seed << " after settling";
    }
  }
}

TEST(ResetPhysics, SettledPickPlaceObjectsStayInTheSourceBin) {
  for (const char* name : {"RS-Milk", "RS-Cereal", "RS-CanBread", "RS-CerealMilk"}) {
    TestScene s(name);
    s.Reset(9);
    s.Step(500);
    for (const ObjectInfo& o : s.info().objects) {
      if (!o.movable) continue;
      const Eigen::Vector3d p = s.Body(o.name);
      EXPECT_NEAR(p.x(), BinsGeometry::kBin1X, 0.2) << name << " " << o.name;
      EXPECT_NEAR(p.y(), BinsGeometry::kBin1Y, 0.25) << name << " " << o.name;
      EXPECT_GT(p.z(), 0.80) << name << " " << o.name;
      EXPECT_LT(p.z(), 0.90) << name << " " << o.name << " upright and resting on the floor";
    }
  }
}

}  // namespace
}  // namespace envs::robosuite::testing

// NutAssembly physics (envs/robosuite/README.md, "physics cost"): the nuts touch the table only through their
// invisible feet (soles and handle tips), which must leave what the task tests unchanged: a dropped nut lands on
// the table (flat or tilted) and not inside it, is held as firmly as before, slides down its peg, meets the
// other nut; a resting nut stays put with few contacts; the robot still meets the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "envs/registry.h"
#include "tests/robosuite/rs_test_scene.h"

namespace envs::robosuite::testing {
namespace {

using P = PegsGeometry;
using N = NutGeometry;

struct NutCase {
  const char* task;
  const char* body;
  const char* joint;
  double peg_x, peg_y;
  int max_resting_contacts;  // the earlier model (every wall box on the table) made 20 (square) and 36 (round)
};
const NutCase kSquare{"RS-NutSquare", "square_nut", "square_nut_joint", P::kSquarePegX, P::kSquarePegY, 6};
const NutCase kRound{"RS-NutRound", "round_nut", "round_nut_joint", P::kRoundPegX, P::kRoundPegY, 10};

// Contacts in the current data that involve a geom of `body`.
int ContactsOf(const mjModel* m, const mjData* d, int body) {
  int n = 0;
  for (int i = 0; i < d->ncon; ++i)
    n += m->geom_bodyid[d->contact[i].geom1] == body || m->geom_bodyid[d->contact[i].geom2] == body;
  return n;
}

// Lowest world z of the nut's shape (its wall and handle boxes), m.
double LowestZ(const mjModel* m, const mjData* d, const std::vector<int>& geoms) {
  double lowest = 1e9;
  for (int g : geoms) {
    const mjtNum* R = d->geom_xmat + 9 * g;  // row-major; row 2 holds world z of the geom axes
    const mjtNum* half = m->geom_size + 3 * g;
    const double reach = std::abs(R[6]) * half[0] + std::abs(R[7]) * half[1] + std::abs(R[8]) * half[2];
    lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - reach);
  }
  return lowest;
}

const ObjectInfo& Object(const TestScene& s, const std::string& name) {
  for (const ObjectInfo& o : s.info().objects)
    if (o.name == name) return o;
  throw std::logic_error("no object " + name);
}

TEST(NutPhysics, RestingNutStaysPutWithFewContacts) {
  for (const NutCase& c : {kSquare, kRound}) {
    TestScene s(c.task);
    for (uint64_t seed = 0; seed < 3; ++seed) {
      s.Reset(seed);
      s.Step(500);
      const Eigen::Vector3d before = s.Body(c.body);
      s.Step(250);
      const int body = Object(s, c.body).body_id;
      const int contacts = ContactsOf(s.model(), s.data(), body);
      EXPECT_GE(contacts, 3) << c.task << " seed " << seed << ": the nut must be supported";
      EXPECT_LE(contacts, c.max_resting_contacts) << c.task << " seed " << seed;
      EXPECT_LT((s.Body(c.body) - before).norm(), 1e-4) << c.task << " seed " << seed << " moved at rest";
      EXPECT_NEAR(LowestZ(s.model(), s.data(), Object(s, c.body).geom_ids), P::kTableTopZ, 1e-3)
          << c.task << " seed " << seed << " rests on the table top";
    }
  }
}

// How far (m) the lowest point of a flat-lying nut is below the table top after 0.5 s pressed straight down by
// `force` N at its origin or at its handle site.
double SinkUnderLoad(TestScene* s, const NutCase& c, double force, bool at_handle) {
  s->Reset(0);
  s->Step(250);
  const int body = Object(*s, c.body).body_id;
  const std::string site = std::string(c.body) + "_handle_site";
  for (int i = 0; i < 250; ++i) {
    const Eigen::Vector3d at = at_handle ? s->Site(site) : s->Body(c.body);
    const Eigen::Vector3d com = Eigen::Map<const Eigen::Vector3d>(s->data()->xipos + 3 * body);
    const Eigen::Vector3d f(0, 0, -force), torque = (at - com).cross(f);
    for (int k = 0; k < 3; ++k) {
      s->data()->xfrc_applied[6 * body + k] = f[k];
      s->data()->xfrc_applied[6 * body + 3 + k] = torque[k];
    }
    s->Step(1);
  }
  return P::kTableTopZ - LowestZ(s->model(), s->data(), Object(*s, c.body).geom_ids);
}

TEST(NutPhysics, NutPressedOntoTheTableYieldsLittle) {
  // Fingers pressing a flat nut down, here 20 N at its origin or 5 N at its handle site: the table holds it about
  // as the earlier model did. Sink in mm, square / round, at the origin and at the handle: earlier model 1.77 /
  // 0.80 and 1.35 / 0.99; now 1.74 / 0.80 and 0.77 / 0.64; feet with the walls' own contact parameters 7.2 /
  // 3.1 and 1.6 / 1.2, enough to tip the nut under the fingers and lose a grasp (envs/robosuite/README.md,
  // "Physics cost").
  for (const NutCase& c : {kSquare, kRound}) {
    TestScene s(c.task);
    const double at_origin = SinkUnderLoad(&s, c, 20.0, false), at_handle = SinkUnderLoad(&s, c, 5.0, true);
    EXPECT_LT(at_origin, 2.5e-3) << c.task;
    EXPECT_LT(at_handle, 2.0e-3) << c.task;
    EXPECT_GT(at_origin, 0.0) << c.task << ": a soft contact yields a little";
  }
}

TEST(NutPhysics, TiltedNutLandsOnTheTableNotInIt) {
  for (const NutCase& c : {kSquare, kRound}) {
    TestScene s(c.task);
    for (double yaw : {0.0, 0.4, 1.3, 2.9}) {
      s.Reset(1);
      const int joint = mj_name2id(s.model(), mjOBJ_JOINT, c.joint);
      const int qadr = s.model()->jnt_qposadr[joint];
      // Tilted 50 degrees about a horizontal axis at `yaw`, lowest corner 1 cm above the table.
      const Eigen::Vector3d axis(std::cos(yaw), std::sin(yaw), 0);
      const Eigen::Quaterniond q(Eigen::AngleAxisd(50 * M_PI / 180, axis) *
                                 Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      const double pose[7] = {0.0, 0.0, 0.90, q.w(), q.x(), q.y(), q.z()};
      std::copy(pose, pose + 7, s.data()->qpos + qadr);
      s.Forward();
      const std::vector<int>& geoms = Object(s, c.body).geom_ids;
      s.data()->qpos[qadr + 2] += P::kTableTopZ + 0.01 - LowestZ(s.model(), s.data(), geoms);
      double deepest = 1e9;
      for (int i = 0; i < 750; ++i) {
        s.Step(1);
        deepest = std::min(deepest, LowestZ(s.model(), s.data(), geoms));
      }
      // Soft contacts (solref 0.02 s) let the landing corner sink ~8 mm for a moment in the earlier model too; a
      // corner the table did not see would go through it.
      EXPECT_GT(deepest, P::kTableTopZ - 0.01) << c.task << " yaw " << yaw << ": a corner went into the table";
      EXPECT_NEAR(LowestZ(s.model(), s.data(), geoms), P::kTableTopZ, 1e-3) << c.task << " yaw " << yaw;
      EXPECT_NEAR(s.Body(c.body).z(), P::kTableTopZ + N::kBarHalfZ, 2e-3) << c.task << " yaw " << yaw << " lies flat";
    }
  }
}

TEST(NutPhysics, NutDroppedOverItsPegSlidesDownToTheTable) {
  for (const NutCase& c : {kSquare, kRound}) {
    TestScene s(c.task);
    for (double yaw : {0.0, 0.1}) {
      s.Reset(2);
      s.SetObject(c.joint, {c.peg_x, c.peg_y, P::kPegZ + P::kPegHalfZ + 0.015}, yaw);
      s.Step(1000);
      const Eigen::Vector3d p = s.Body(c.body);
      EXPECT_NEAR(p.z(), P::kTableTopZ + N::kBarHalfZ, 2e-3) << c.task << " yaw " << yaw << " on the table";
      EXPECT_LT(std::hypot(p.x() - c.peg_x, p.y() - c.peg_y), P::kOnPegXY) << c.task << " yaw " << yaw;
      EXPECT_TRUE(s.Success()) << c.task << " yaw " << yaw;
    }
  }
}

TEST(NutPhysics, PegStopsANutThatMissesTheHole) {
  // The hole is not the sole's business: a nut dropped with its wall on the peg top stays up there.
  TestScene s("RS-NutSquare");
  s.Reset(2);
  s.SetObject("square_nut_joint", {P::kSquarePegX - N::kSquareSide, P::kSquarePegY, P::kPegZ + P::kPegHalfZ + 0.012});
  s.Step(100);
  EXPECT_GT(s.Body("square_nut").z(), P::kPegZ);
}

TEST(NutPhysics, NutsTouchEachOther) {
  // Side by side with 1 mm overlap (the round nut turned so that its handle points away): the walls meet.
  TestScene s("RS-NutAssembly");
  s.Reset(4);
  const double z = P::kTableTopZ + N::kBarHalfZ;
  s.SetObject("square_nut_joint", {0.0, 0.15, z});
  const double apart = N::kSquareBarA[1] + N::kRingRadius + N::kRingBox[0] - 0.001;  // outer faces 1 mm into each other
  s.SetObject("round_nut_joint", {-apart, 0.15, z}, M_PI);
  s.Forward();
  const mjModel* m = s.model();
  const int square = Object(s, "square_nut").body_id, round = Object(s, "round_nut").body_id;
  int between = 0;
  for (int i = 0; i < s.data()->ncon; ++i) {
    const int b1 = m->geom_bodyid[s.data()->contact[i].geom1], b2 = m->geom_bodyid[s.data()->contact[i].geom2];
    between += (b1 == square && b2 == round) || (b1 == round && b2 == square);
  }
  EXPECT_GT(between, 0);
}

TEST(NutPhysics, FeetAreNotPartOfTheNutsShape) {
  TestScene s("RS-NutAssembly");
  for (const char* name : {"square_nut", "round_nut"}) {
    const ObjectInfo& nut = Object(s, name);
    const std::vector<int> all = GeomsOfSubtree(s.model(), nut.body_id);
    EXPECT_EQ(all.size(), nut.geom_ids.size() + (std::string(name) == "square_nut" ? 3 : 4)) << name;
    double volume = 0;  // of the shape boxes, m^3
    for (int g : nut.geom_ids) {
      const mjtNum* half = s.model()->geom_size + 3 * g;
      volume += 8 * half[0] * half[1] * half[2];
    }
    EXPECT_NEAR(s.model()->body_mass[nut.body_id], N::kDensity * volume, 1e-9) << name << ": feet add no mass";
    for (int g : all) {
      if (std::find(nut.geom_ids.begin(), nut.geom_ids.end(), g) != nut.geom_ids.end()) continue;
      EXPECT_EQ(s.model()->geom_contype[g], 0) << name << ": a foot pushes nothing";
      EXPECT_GE(s.model()->geom_group[g], 3) << name << ": a foot is in a group the renderer hides";
    }
  }
}

TEST(NutPhysics, RobotStillMeetsTheTable) {
  auto env = MakeEnv("RS-NutAssembly");
  const mjModel* m = env->model();
  const int table = mj_name2id(m, mjOBJ_GEOM, "table_support");
  ASSERT_GE(table, 0);
  const int hand = mj_name2id(m, mjOBJ_BODY, "robot0_right_hand");
  ASSERT_GE(hand, 0);
  const int robot_root = m->body_rootid[hand];
  int robot_geoms = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->body_rootid[m->geom_bodyid[g]] != robot_root || m->geom_contype[g] + m->geom_conaffinity[g] == 0) continue;
    ++robot_geoms;
    EXPECT_TRUE((m->geom_contype[g] & m->geom_conaffinity[table]) || (m->geom_contype[table] & m->geom_conaffinity[g]))
        << "robot geom " << g << " (" << (mj_id2name(m, mjOBJ_GEOM, g) ?: "unnamed") << ") passes through the table";
  }
  EXPECT_GT(robot_geoms, 10);
}

}  // namespace
}  // namespace envs::robosuite::testing

// The libraries can express the pick tasks: a scripted primitive sequence (from privileged object and region poses)
// solves RS-Lift, RS-Can (robosuite library) and MW-BinPick (Meta-World library) on >= 90% of 50 seeds, run through
// the RAPS env wrapper (horizon in primitives).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "methods/raps/raps_env.h"
#include "tests/raps/raps_test_util.h"

namespace methods::raps {
namespace {

using testing::ActionFor;
using testing::Call;
using testing::MakeCall;

constexpr double kHover = 0.06;    // above the object's origin before top_grasp (a short descent drifts less), m
constexpr double kCarryZ = 1.05;   // carry height: over the bin walls (0.90 m), near the shoulder's for reach, m
constexpr double kInside = 0.04;   // the release point lies this far inside the region's walls, m
constexpr double kCentred = 0.001; // align again while the hand is this far (xy) off the object's axis, m
constexpr double kArrived = 0.01;  // carry again while the hand is this far (xy) from the release point, m
constexpr int kMaxAligns = 2;
// MW-BinPick (envs/metaworld/README.md, "Bin picking"): the grasp point's box inside the red bin, the carry height
// over the 6 cm walls with the 4 cm cube held at the fingertips, the cube's half size.
const Eigen::Vector2d kMwGraspLo(-0.19, 0.67), kMwGraspHi(-0.05, 0.73);
constexpr double kMwCarryZ = 0.15;
constexpr double kMwCubeHalf = 0.02;
// MW-Assembly: the wrench handle's centre lies this far from the ring's centre along the wrench's local -y, m.
constexpr double kWrenchHandle = 0.13;      // extra moves over the object at most
constexpr int kSeeds = 50;

int ObjectNamed(const envs::TaskInfo& task, const std::string& label) {
  for (size_t i = 0; i < task.objects.size(); ++i)
    for (const std::string& l : task.objects[i].labels)
      if (l == label) return static_cast<int>(i);
  ADD_FAILURE() << task.name << " has no object labelled " << label;
  return 0;
}

const envs::RegionInfo& RegionNamed(const envs::TaskInfo& task, const std::string& label) {
  for (const envs::RegionInfo& r : task.regions)
    for (const std::string& l : r.labels)
      if (l == label) return r;
  ADD_FAILURE() << task.name << " has no region labelled " << label;
  return task.regions.front();
}

// The point of `region` nearest to `from` (xy), kInside within its walls: the release point within the arm's reach
// (a bin compartment's centre can lie beyond it at carry height).
Eigen::Vector2d NearestInside(const envs::RegionInfo& region, const Eigen::Vector2d& from) {
  const Eigen::Vector2d lo = region.center_w.head<2>() - region.half_extent.head<2>() + Eigen::Vector2d::Constant(kInside);
  const Eigen::Vector2d hi = region.center_w.head<2>() + region.half_extent.head<2>() - Eigen::Vector2d::Constant(kInside);
  return from.cwiseMax(lo).cwiseMin(hi);
}

// The script, closed loop: each call reads the poses the previous one left. Grasp the plan's first object from
// above: move over it (again while off its axis by more than kCentred: a grasp off the axis across the closing
// direction lets the can squeeze out later), open, top_grasp, close once more for a firm grip, lift. For a place
// stage: move over the region (again until within kArrived: one goto covers ~0.6 m within its cap), open. The
// repeats use only the primitives the horizon has to spare.
class PickPlaceScript {
 public:
  explicit PickPlaceScript(RapsAgentEnv& env)
      : place_(env.env().task().plan.size() > 1), spare_(env.horizon() - (place_ ? 7 : 5)) {}

  Call Next(RapsAgentEnv& env) {
    const envs::TaskInfo& task = env.env().task();
    const Eigen::Vector3d ee = env.last_obs().ee_pos_w;
    const Eigen::Vector3d obj = env.env().GetState().objects[ObjectNamed(task, task.plan[0].region)].pos_w;
    switch (phase_) {
      case 0:
        ++phase_;
        return MakeCall("move_delta_ee_pose", {obj.x() - ee.x(), obj.y() - ee.y(), obj.z() + kHover - ee.z()});
      case 1:
        if ((obj - ee).head<2>().norm() > kCentred && aligns_ < kMaxAligns && Spare()) {
          ++aligns_;
          return MakeCall("move_delta_ee_pose", {obj.x() - ee.x(), obj.y() - ee.y(), 0.0});
        }
        ++phase_;
        return MakeCall("open_gripper", {});
      case 2: ++phase_; return MakeCall("top_grasp", {ee.z() - obj.z()});
      case 3: ++phase_; return MakeCall("close_gripper", {});
      case 4: ++phase_; return MakeCall("lift", {(place_ ? kCarryZ : ee.z() + 0.15) - ee.z()});
      default: break;
    }
    if (!place_) return MakeCall("lift", {0.0});
    const Eigen::Vector2d goal = NearestInside(RegionNamed(task, task.plan[1].region), ee.head<2>());
    if (phase_ == 5 && ((goal - ee.head<2>()).norm() > kArrived && (!carried_ || Spare()))) {
      carried_ = true;
      return MakeCall("move_delta_ee_pose", {goal.x() - ee.x(), goal.y() - ee.y(), 0.0});
    }
    phase_ = 6;
    return MakeCall("open_gripper", {});
  }

 private:
  bool Spare() { return spare_-- > 0; }

  bool place_;
  int spare_;          // primitives beyond the minimal script (5 for a pick, 7 for a pick-place)
  int phase_ = 0;
  int aligns_ = 0;     // extra moves over the object so far
  bool carried_ = false;
};

// Meta-World's pick and place, closed loop as above, with the Meta-World library (RAPS's top_x_y_grasp: open, move
// y, move x, move z, close): grasp, lift the object to its carry height, carry it over the place point (again
// while more than 1 cm off), lower it, open. The held object, not the hand, is aimed (its offset from the hand is
// re-read). MW-BinPick: the grasp point is clamped into the red bin's middle (the open claws then clear its walls,
// as Meta-World's own policy does); the cube is carried over the walls and lowered onto the blue bin's floor.
// MW-Assembly: the wrench is grasped 1 cm behind its handle's centre toward the ring, the ring is carried 3 cm over
// the peg's top, centred on the peg and lowered to 8 cm below the top.
class MetaWorldPickPlaceScript {
 public:
  explicit MetaWorldPickPlaceScript(RapsAgentEnv& env)
      : assembly_(env.env().task().name == "MW-Assembly"), spare_(env.horizon() - 5) {}

  Call Next(RapsAgentEnv& env) {
    const Library& lib = MetaWorldLibrary();
    const envs::TaskInfo& task = env.env().task();
    const envs::State state = env.env().GetState();
    const Eigen::Vector3d ee = env.last_obs().ee_pos_w;
    const envs::ObjectState& obj = state.objects[ObjectNamed(task, task.plan[0].region)];
    const Eigen::Vector3d held = ee - obj.pos_w;  // the hand's offset from the object while it holds it
    const Eigen::Vector3d place = PlacePoint(task, state);
    switch (phase_) {
      case 0: {
        ++phase_;
        const Eigen::Vector3d at = GraspPoint(obj);
        return MakeCall("top_x_y_grasp", {at.x() - ee.x(), at.y() - ee.y(), at.z() - ee.z()}, lib);
      }
      case 1: ++phase_; return MakeCall("lift", {CarryZ(place) + held.z() - ee.z()}, lib);
      case 2: {
        const Eigen::Vector2d goal = place.head<2>() + held.head<2>();
        if ((goal - ee.head<2>()).norm() > kArrived && (!carried_ || Spare())) {
          carried_ = true;
          return MakeCall("move_delta_ee_pose", {goal.x() - ee.x(), goal.y() - ee.y(), 0.0}, lib);
        }
        ++phase_;
        return MakeCall("drop", {obj.pos_w.z() - LowerZ(place)}, lib);
      }
      default: return MakeCall("open_gripper", {}, lib);
    }
  }

 private:
  bool Spare() { return spare_-- > 0; }
  // Where the fingertips close.
  Eigen::Vector3d GraspPoint(const envs::ObjectState& obj) const {
    if (!assembly_) {
      Eigen::Vector3d at = obj.pos_w;
      at.head<2>() = at.head<2>().cwiseMax(kMwGraspLo).cwiseMin(kMwGraspHi);
      return at;
    }
    return obj.pos_w + obj.quat_w * Eigen::Vector3d(0, -(kWrenchHandle - 0.01), 0);
  }
  // The place point: the blue bin's centre on its floor, or the peg's top.
  Eigen::Vector3d PlacePoint(const envs::TaskInfo& task, const envs::State& state) const {
    const envs::RegionInfo& region = RegionNamed(task, task.plan[1].region);
    if (!assembly_) return {region.center_w.x(), region.center_w.y(), region.support_z};
    return state.objects[region.object_index].pos_w + Eigen::Vector3d(0, 0, region.half_extent.z());
  }
  // The object's height for the carry and its height after the drop, m.
  double CarryZ(const Eigen::Vector3d& place) const { return assembly_ ? place.z() + 0.03 : kMwCarryZ; }
  double LowerZ(const Eigen::Vector3d& place) const {
    return assembly_ ? place.z() - 0.08 : place.z() + kMwCubeHalf + 0.005;
  }

  bool assembly_;
  int spare_;  // primitives beyond the minimal script (5)
  int phase_ = 0;
  bool carried_ = false;
};

template <class Script>
double ScriptedSuccessRate(const std::string& task_name) {
  RapsEnvOptions opt;
  RapsAgentEnv env(envs::MakeEnv(task_name), opt);
  int solved = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    env.Reset(1000 + seed);
    bool success = false;
    std::string trace;
    Script script(env);
    const Library& lib = *env.selection().library;
    for (int k = 0; k < env.horizon(); ++k) {
      const Call c = script.Next(env);
      const rl::AgentStep s = env.Step(ActionFor(c, lib));
      const envs::TaskInfo& task = env.env().task();
      const int obj = ObjectNamed(task, task.plan[0].region);
      trace += fmt::format(" {}:{}(ee {:.3f} {:.3f} {:.3f} obj {:.3f} {:.3f} {:.3f} held {})", k,
                           lib.primitives[c.primitive].name, env.last_obs().ee_pos_w.x(),
                           env.last_obs().ee_pos_w.y(), env.last_obs().ee_pos_w.z(),
                           env.env().GetState().objects[obj].pos_w.x(), env.env().GetState().objects[obj].pos_w.y(),
                           env.env().GetState().objects[obj].pos_w.z(), env.env().IsGrasped(obj));
      success = success || s.success;
      if (success || s.truncated || s.terminated) break;
    }
    if (!success && std::getenv("RAPS_TRACE")) std::printf("seed %d:%s\n", 1000 + seed, trace.c_str());
    solved += success ? 1 : 0;
  }
  const double rate = static_cast<double>(solved) / kSeeds;
  std::printf("[ scripted ] %s: %d of %d seeds solved (%.2f)\n", task_name.c_str(), solved, kSeeds, rate);
  ::testing::Test::RecordProperty(task_name + "_scripted_success", std::to_string(rate));
  return rate;
}

TEST(ScriptedPrimitives, SolveRsLift) { EXPECT_GE(ScriptedSuccessRate<PickPlaceScript>("RS-Lift"), 0.9); }
TEST(ScriptedPrimitives, SolveRsCan) { EXPECT_GE(ScriptedSuccessRate<PickPlaceScript>("RS-Can"), 0.9); }
TEST(ScriptedPrimitives, SolveMwBinPick) {
  EXPECT_GE(ScriptedSuccessRate<MetaWorldPickPlaceScript>("MW-BinPick"), 0.9);
}
TEST(ScriptedPrimitives, SolveMwAssembly) {
  EXPECT_GE(ScriptedSuccessRate<MetaWorldPickPlaceScript>("MW-Assembly"), 0.9);
}

}  // namespace
}  // namespace methods::raps

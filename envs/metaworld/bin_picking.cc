// MW-BinPick (MW: sawyer_bin_picking_v2.py, binA.xml, binB.xml, objA.xml): a 4 cm cube in the red bin; success
// once it is within 5 cm of the blue bin's origin. Numbers: envs/metaworld/README.md, "Bin picking".
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "envs/core/mujoco_util.h"
#include "envs/metaworld/metaworld_tasks.h"
#include "envs/metaworld/mw_common.h"

namespace envs::metaworld {
namespace {

const Eigen::Vector3d kStartBin(-0.12, 0.7, 0.0);  // red
const Eigen::Vector3d kGoalBin(0.12, 0.7, 0.0);    // blue: its body origin is the target
constexpr double kCubeHalf = 0.02;
constexpr double kCubeDropZ = 0.04;                // the cube's start height before the reset settles it
constexpr double kTargetRadius = 0.05;

std::string BinXml(const std::string& name, const Eigen::Vector3d& pos, const char* rgba) {
  std::string xml = fmt::format("<body name=\"{}\" pos=\"{} {} {}\">\n", name, pos.x(), pos.y(), pos.z());
  const std::string colour = fmt::format("rgba=\"{}\"", rgba);
  xml += FixedBox(name + "_floor", {0, 0, 0.005}, {0.1, 0.1, 0.005}, colour);
  xml += FixedBox(name + "_wall_near", {0, -0.095, 0.03}, {0.1, 0.005, 0.03}, colour);
  xml += FixedBox(name + "_wall_far", {0, 0.095, 0.03}, {0.1, 0.005, 0.03}, colour);
  xml += FixedBox(name + "_wall_right", {0.095, 0, 0.03}, {0.005, 0.09, 0.03}, colour);
  xml += FixedBox(name + "_wall_left", {-0.095, 0, 0.03}, {0.005, 0.09, 0.03}, colour);
  return xml + "</body>\n";
}

class BinPickTask final : public MetaWorldTask {
 public:
  explicit BinPickTask(MetaWorldSpec spec) : MetaWorldTask(std::move(spec)) {}

  // Meta-World's compute_reward: caging x in-place, a grasp bonus with a floor funnel, 10 on success. The initial
  // cube-to-target distance is the in-place margin (taken at the first step, as Meta-World's first call).
  double Reward(const mjModel*, const mjData* d) const override {
    const Eigen::Vector3d hand = HandPos(d, sawyer_);
    const Eigen::Vector3d obj = BodyPos(d, cube_body_);
    const double target_to_obj = (obj - kGoalBin).norm();
    const double margin = target_to_obj_init_ > 0 ? target_to_obj_init_ : target_to_obj;
    const double in_place = Tolerance(target_to_obj, 0, kTargetRadius, margin);
    const double radii[2] = {(hand.head<2>() - start_.obj_init.head<2>()).norm(),
                             (hand.head<2>() - kGoalBin.head<2>()).norm()};
    double floor = 1e9;
    for (double r : radii) floor = std::min(floor, r > 0.03 ? 0.02 * std::log(r - 0.03) + 0.2 : 0.0);
    const double above_floor = hand.z() >= floor ? 1.0 : Tolerance(std::max(floor - hand.z(), 0.0), 0, 0.01, 0.05);
    CagingParams p{0.015, 0.05, 0.01, 0.01};
    p.desired_effort = 0.7;
    const double grasped = GripperCaging(d, sawyer_, obj, start_, p);
    double reward = Hamacher(grasped, in_place);
    const bool near = (obj - hand).norm() < 0.04;
    const bool pinched_without_obj = FingerGapNormalized(d, sawyer_) < 0.43;
    const bool lifted = obj.z() - 0.02 > start_.obj_init.z();
    if (near && lifted && !pinched_without_obj) reward += 1.0 + 5.0 * Hamacher(above_floor, in_place);
    return target_to_obj < kTargetRadius ? 10.0 : reward;
  }

  bool Success(const mjModel*, const mjData* d) const override {
    return (BodyPos(d, cube_body_) - kGoalBin).norm() <= kTargetRadius;
  }

  void AfterStep(const mjModel*, const mjData* d) override {
    if (target_to_obj_init_ < 0) target_to_obj_init_ = (BodyPos(d, cube_body_) - kGoalBin).norm();
  }

 protected:
  std::string ObjectsXml() const override {
    std::string xml = BinXml("red_bin", kStartBin, "0.75 0.15 0.15 1") + BinXml("blue_bin", kGoalBin, "0.15 0.3 0.8 1");
    xml += fmt::format("<body name=\"cube\" pos=\"{} {} {}\">\n<freejoint name=\"cube_joint\"/>\n", kStartBin.x(),
                       kStartBin.y(), kCubeDropZ);
    xml += fmt::format("<geom name=\"cube_geom\" contype=\"1\" conaffinity=\"1\" condim=\"4\" solref=\"0.01 1\" "
                       "solimp=\"0.99 0.99 0.01\" type=\"box\" size=\"{} {} {}\" mass=\"0.1\" "
                       "rgba=\"0.2 0.75 0.3 1\"/>\n", kCubeHalf, kCubeHalf, kCubeHalf);
    return xml + "</body>\n";
  }

  void AddObjects(TaskInfo* info) const override {
    info->objects = {ObjectInfo{"cube", {"cube in red bin", "cube", "small green cube", "green cube"}, -1, {}, true},
                     ObjectInfo{"red_bin", {"red bin"}, -1, {}, false},
                     ObjectInfo{"blue_bin", {"blue bin"}, -1, {}, false}};
    RegionInfo bin;
    bin.name = "blue_bin";
    bin.labels = {"blue bin"};
    bin.center_w = kGoalBin + Eigen::Vector3d(0, 0, 0.03);
    bin.half_extent = Eigen::Vector3d(0.09, 0.09, 0.03);
    bin.object_index = 2;
    bin.support_z = 0.01;
    info->regions = {bin};
  }

  void BindObjects(const mjModel* m, TaskInfo* info) override {
    cube_body_ = RequireId(m, mjOBJ_BODY, "cube");
    cube_joint_ = RequireId(m, mjOBJ_JOINT, "cube_joint");
    const int bodies[3] = {cube_body_, RequireId(m, mjOBJ_BODY, "red_bin"), RequireId(m, mjOBJ_BODY, "blue_bin")};
    for (int o = 0; o < 3; ++o) {
      info->objects[o].body_id = bodies[o];
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->geom_bodyid[g] == bodies[o]) info->objects[o].geom_ids.push_back(g);
      }
    }
  }

  // goal = (cube x, y, z unused, target xyz unused: the blue bin is fixed). The cube keeps the height the reset's
  // settling gave it (it drops from 4 cm into the red bin), as Meta-World reads it before moving the cube.
  Eigen::Vector3d PlaceObjects(const mjModel* m, mjData* d, const Eigen::VectorXd& goal) override {
    const Eigen::Vector3d pos(goal[0], goal[1], BodyPos(d, cube_body_).z());
    SetFreeJoint(m, d, cube_joint_, pos, Eigen::Vector4d(1, 0, 0, 0));
    target_to_obj_init_ = -1;
    return pos;
  }

 private:
  int cube_body_ = -1, cube_joint_ = -1;
  double target_to_obj_init_ = -1;  // m; -1 until the first step of the episode
};

}  // namespace

std::unique_ptr<Task> MakeBinPickTask(int goal) {
  MetaWorldSpec s;
  s.name = "MW-BinPick";
  s.description = "move the cube in the red bin into the blue bin.";
  s.plan = {{"cube in red bin", "grasp"}, {"blue bin", "place"}};
  s.hand_init = Eigen::Vector3d(0, 0.6, 0.2);
  s.hand_low = Eigen::Vector3d(-0.5, 0.40, 0.07);
  s.hand_high = Eigen::Vector3d(0.5, 1.0, 0.5);
  s.goals.lo.resize(6);
  s.goals.hi.resize(6);
  s.goals.lo << -0.21, 0.65, 0.02, 0.1199, 0.699, -0.001;
  s.goals.hi << -0.03, 0.75, 0.02, 0.1201, 0.701, 0.001;
  s.goal = goal;
  return std::make_unique<BinPickTask>(std::move(s));
}

}  // namespace envs::metaworld

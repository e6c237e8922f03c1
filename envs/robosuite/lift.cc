// RS-Lift (RS: lift.py): a red cube on a table; success once it is 4 cm above the table.
#include <fmt/format.h>

#include <cmath>

#include "envs/robosuite/robosuite_tasks.h"
#include "envs/robosuite/rs_common.h"

namespace envs::robosuite {
namespace {

using G = LiftGeometry;

class LiftTask final : public Task {
 public:
  TaskInfo Info() const override {
    TaskInfo info;
    info.name = "RS-Lift";
    info.suite = "robosuite";
    info.description = "lift the red cube.";
    info.horizon = 25;
    info.action_dim = 7;
    info.plan = {{"red cube", "grasp"}};
    info.objects = {NamedObject("cube", {"red cube", "cube"}, true)};
    return info;
  }

  std::string SceneXml() const override {
    std::string xml = FloorXml();
    xml += TableXml("table", 0, 0, G::kTableTopZ, G::kTableSize, G::kTableSize, G::kTableThickness, true);
    xml += fmt::format("<body name=\"cube\" pos=\"0 0 {:.6g}\">\n<freejoint name=\"cube_joint\"/>\n",
                       G::kTableTopZ + G::kInitDrop + G::kCubeHalf);
    xml += BoxGeom("cube_geom", {0, 0, 0}, {G::kCubeHalf, G::kCubeHalf, G::kCubeHalf},
                   fmt::format("density=\"{}\" friction=\"1 0.005 0.0001\" rgba=\"0.9 0.1 0.1 1\"", G::kCubeDensity));
    return xml + "</body>\n";
  }

  void Bind(const mjModel* model, TaskInfo* info) override {
    robot_ = FindRobotHandles(model);
    cube_body_ = RequireId(model, mjOBJ_BODY, "cube", "RS-Lift");
    cube_joint_ = RequireId(model, mjOBJ_JOINT, "cube_joint", "RS-Lift");
    cube_geoms_ = GeomsOfSubtree(model, cube_body_);
    info->objects[0].body_id = cube_body_;
    info->objects[0].geom_ids = cube_geoms_;
  }

  void InitializeEpisode(const mjModel* model, mjData* data, Rng* rng) override {
    const double x = Uniform(rng, -G::kInitXYRange, G::kInitXYRange);
    const double y = Uniform(rng, -G::kInitXYRange, G::kInitXYRange);
    const double yaw = Uniform(rng, 0, 2 * M_PI);
    SetFreeJointPose(model, data, cube_joint_, {x, y, G::kTableTopZ + G::kInitDrop + G::kCubeHalf}, yaw);
  }

  // robosuite: 2.25 on success, else reach + 0.25 grasp; then x reward_scale (1) / 2.25.
  double Reward(const mjModel* model, const mjData* data) const override {
    if (Success(model, data)) return 1.0;
    const double reach = Closeness((GripPos(data, robot_) - BodyPos(data, cube_body_)).norm());
    const double grasp = CheckGrasp(data, robot_, cube_geoms_) ? G::kGraspBonus : 0.0;
    return (reach + grasp) / G::kSuccessReward;
  }

  bool Success(const mjModel* model, const mjData* data) const override {
    return BodyPos(data, cube_body_).z() > G::kTableTopZ + G::kSuccessHeight;
  }

 private:
  RobotHandles robot_;
  int cube_body_ = -1;
  int cube_joint_ = -1;
  std::vector<int> cube_geoms_;
};

}  // namespace

std::unique_ptr<Task> MakeLiftTask() { return std::make_unique<LiftTask>(); }

}  // namespace envs::robosuite

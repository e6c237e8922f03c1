#include "envs/core/table_cube_task.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>

#include "envs/core/mujoco_env.h"
#include "envs/core/mujoco_util.h"
#include "envs/registry.h"

namespace envs {
namespace {

constexpr double kTableTopZ = 0.8;
constexpr double kCubeHalf = 0.02;
constexpr double kLiftHeight = 0.04;  // success when the cube centre is this far above its resting height
// The free hand's base = its grip site at zero joints: where the Panda's grip site is at reset, m.
const Eigen::Vector3d kFreeHandBase(-0.10, 0.0, 1.01);

class TableCubeTask final : public Task {
 public:
  explicit TableCubeTask(std::string robot) : robot_(std::move(robot)) {}

  TaskInfo Info() const override {
    TaskInfo info;
    info.name = robot_ == "panda" ? kTableCubeTaskName : kTableCubeFreeHandTaskName;
    info.suite = "core";
    info.description = "lift the red cube";
    info.horizon = 25;
    info.plan = {{"red cube", "grasp"}};
    ObjectInfo cube;
    cube.name = "cube";
    cube.labels = {"red cube", "cube"};
    info.objects = {cube};
    return info;
  }

  std::string SceneXml() const override {
    return R"(
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.55 0.5 0.45 1"/>
    <body name="table" pos="0 0 0.775">
      <geom name="table_collision" type="box" size="0.4 0.4 0.025" rgba="0.75 0.72 0.68 1" friction="1 0.005 0.0001"/>
      <geom name="table_leg1" type="cylinder" size="0.025 0.3875" pos="0.35 0.35 -0.4125" rgba="0.4 0.4 0.4 1"/>
      <geom name="table_leg2" type="cylinder" size="0.025 0.3875" pos="-0.35 0.35 -0.4125" rgba="0.4 0.4 0.4 1"/>
      <geom name="table_leg3" type="cylinder" size="0.025 0.3875" pos="0.35 -0.35 -0.4125" rgba="0.4 0.4 0.4 1"/>
      <geom name="table_leg4" type="cylinder" size="0.025 0.3875" pos="-0.35 -0.35 -0.4125" rgba="0.4 0.4 0.4 1"/>
    </body>
    <body name="cube" pos="0 0 0.82">
      <freejoint name="cube_joint"/>
      <geom name="cube_g0" type="box" size="0.02 0.02 0.02" rgba="0.85 0.1 0.1 1" density="500"
            friction="1 0.005 0.0001"/>
    </body>
)";
  }

  RobotPlacement Placement() const override {
    RobotPlacement p;  // the Panda: robosuite's table-task base
    p.robot = robot_;
    if (robot_ == "free_hand") p.base_pos_w = kFreeHandBase;
    return p;
  }

  void Bind(const mjModel* model, TaskInfo* info) override {
    cube_body_ = RequireId(model, mjOBJ_BODY, "cube");
    info->objects[0].body_id = cube_body_;
    info->objects[0].geom_ids = {RequireId(model, mjOBJ_GEOM, "cube_g0")};
    cube_qpos_ = model->jnt_qposadr[RequireId(model, mjOBJ_JOINT, "cube_joint")];
  }

  void InitializeEpisode(const mjModel* model, mjData* data, Rng* rng) override {
    std::uniform_real_distribution<double> offset(-0.03, 0.03);
    data->qpos[cube_qpos_ + 0] = offset(*rng);
    data->qpos[cube_qpos_ + 1] = offset(*rng);
    data->qpos[cube_qpos_ + 2] = kTableTopZ + kCubeHalf;
  }

  double Reward(const mjModel* model, const mjData* data) const override {
    return Success(model, data) ? 1.0 : 0.0;
  }

  bool Success(const mjModel* model, const mjData* data) const override {
    return data->xpos[3 * cube_body_ + 2] > kTableTopZ + kCubeHalf + kLiftHeight;
  }

 private:
  std::string robot_;
  int cube_body_ = -1;
  int cube_qpos_ = -1;
};

}  // namespace

std::unique_ptr<Task> MakeTableCubeTask(const std::string& robot) {
  if (robot != "panda" && robot != "free_hand")
    throw std::invalid_argument(fmt::format("{}: no variant for robot '{}' (valid: panda, free_hand)",
                                            kTableCubeTaskName, robot));
  return std::make_unique<TableCubeTask>(robot);
}

std::vector<std::string> CoreTaskNames() { return {kTableCubeTaskName, kTableCubeFreeHandTaskName}; }

std::unique_ptr<Env> MakeEnvOrCoreTask(const std::string& name) {
  if (name == kTableCubeTaskName) return MakeMujocoEnv(MakeTableCubeTask("panda"));
  if (name == kTableCubeFreeHandTaskName) return MakeMujocoEnv(MakeTableCubeTask("free_hand"));
  return MakeEnv(name);
}

}  // namespace envs

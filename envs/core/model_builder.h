// Model assembly: one MJCF document per task = compiler/option/visual settings + robot defaults + the task's
// assets + lights + the task's robot (robot.h: with its gripper and wrist camera) + the task scene + the fixed
// cameras + the robot's actuators and welds.
#pragma once

#include <string>
#include <vector>

#include "envs/core/robot.h"
#include "envs/core/task.h"

namespace envs {

// A fixed camera of the robosuite table arena (pose in world, MuJoCo convention: looks along -z, y up).
struct FixedCamera {
  const char* name;
  double pos[3];
  double quat[4];  // w x y z
  double fovy_deg;
};
// agentview, frontview, sideview, birdview.
const std::vector<FixedCamera>& DefaultFixedCameras();
// Every camera an assembled model has: the fixed ones plus the robot's wrist camera.
std::vector<std::string> DefaultCameraNames(const RobotSpec& robot);

// The complete MJCF text for `task` with `robot` placed at task.Placement().base_pos_w. A fixed camera whose name already appears in the task's SceneXml()
// (as name="agentview" etc.) is not added, so a task can override any default pose. The scene gets a
// default directional light only when it defines no <light> itself.
std::string AssembleMjcf(const Task& task, const Robot& robot, const std::string& model_name);

}  // namespace envs

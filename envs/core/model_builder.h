// Model assembly: one MJCF document per task = compiler/option/visual settings + robot defaults + the task's
// assets + lights + the Panda (with mount, gripper and wrist camera) + the task scene + the fixed cameras.
#pragma once

#include <string>
#include <vector>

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
// Every camera an assembled model has: the fixed ones plus "eye_in_hand".
std::vector<std::string> DefaultCameraNames();

// The complete MJCF text for `task`. A fixed camera whose name already appears in the task's SceneXml()
// (as name="agentview" etc.) is not added, so a task can override any default pose. The scene gets a
// default directional light only when it defines no <light> itself.
std::string AssembleMjcf(const Task& task, const std::string& model_name);

}  // namespace envs

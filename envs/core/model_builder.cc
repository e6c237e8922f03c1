#include "envs/core/model_builder.h"

#include <fmt/format.h>


namespace envs {

const std::vector<FixedCamera>& DefaultFixedCameras() {
  // Poses of robosuite's table arena cameras (models/assets/arenas/table_arena.xml), fovy 45.
  static const std::vector<FixedCamera> cameras = {
      {"agentview", {0.5, 0.0, 1.35}, {0.653, 0.271, 0.271, 0.653}, 45},
      {"frontview", {1.6, 0.0, 1.45}, {0.56, 0.43, 0.43, 0.56}, 45},
      {"sideview", {-0.0565, 1.2761, 1.4880}, {0.009905, 0.006878, 0.591223, 0.806418}, 45},
      {"birdview", {-0.2, 0.0, 3.0}, {0.7071, 0.0, 0.0, 0.7071}, 45},
  };
  return cameras;
}

std::vector<std::string> DefaultCameraNames(const RobotSpec& robot) {
  std::vector<std::string> names;
  for (const auto& cam : DefaultFixedCameras()) names.push_back(cam.name);
  names.push_back(robot.wrist_camera);
  return names;
}

namespace {

std::string CamerasXml(const std::string& scene) {
  std::string xml;
  for (const auto& c : DefaultFixedCameras()) {
    if (scene.find(fmt::format("name=\"{}\"", c.name)) != std::string::npos) continue;
    xml += fmt::format(
        "    <camera name=\"{}\" mode=\"fixed\" pos=\"{} {} {}\" quat=\"{} {} {} {}\" fovy=\"{}\"/>\n", c.name,
        c.pos[0], c.pos[1], c.pos[2], c.quat[0], c.quat[1], c.quat[2], c.quat[3], c.fovy_deg);
  }
  return xml;
}

std::string LightsXml(const std::string& scene) {
  if (scene.find("<light") != std::string::npos) return "";
  return R"(    <light name="light0" directional="true" castshadow="false" pos="0 0 4" dir="0 0 -1" diffuse="0.45 0.45 0.45" specular="0.1 0.1 0.1"/>
    <light name="light1" directional="true" castshadow="false" pos="2 -1 3" dir="-0.6 0.3 -0.7" diffuse="0.2 0.2 0.2" specular="0.05 0.05 0.05"/>
)";
}

// The <option> element: timestep and Euler always, solver settings only where the task departs from MuJoCo's
// defaults (so the robosuite models stay as they were).
std::string OptionXml(const PhysicsOptions& p) {
  std::string extra;
  if (p.elliptic_cones) extra += " cone=\"elliptic\"";
  if (p.solver_iterations > 0) extra += fmt::format(" iterations=\"{}\"", p.solver_iterations);
  if (p.solver_tolerance > 0) extra += fmt::format(" tolerance=\"{}\"", p.solver_tolerance);
  return fmt::format("<option timestep=\"{}\" integrator=\"Euler\"{}/>", p.timestep_s, extra);
}

}  // namespace

std::string AssembleMjcf(const Task& task, const Robot& robot, const std::string& model_name) {
  const std::string scene = task.SceneXml();
  const RobotPlacement placement = task.Placement();
  const std::string welds = robot.EqualityXml();
  const std::string equality = welds.empty() ? "" : fmt::format("  <equality>\n{}  </equality>\n", welds);
  // Timestep and solver: the task's (robosuite: 2 ms). Observation rendering: no MSAA; shadows are switched off
  // per render.
  return fmt::format(R"(<mujoco model="{name}">
  <compiler autolimits="true" angle="radian"/>
  {option}
  <visual>
    <global offwidth="256" offheight="256"/>
    <quality shadowsize="1024" offsamples="0"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.3 0.3 0.3" specular="0.05 0.05 0.05"/>
  </visual>
  <default>{robot_defaults}  </default>
{assets}
  <worldbody>
{lights}{robot}{scene}
{cameras}  </worldbody>
  <actuator>
{actuators}  </actuator>
{equality}</mujoco>
)",
                     fmt::arg("name", model_name), fmt::arg("option", OptionXml(task.Physics())),
                     fmt::arg("robot_defaults", robot.DefaultXml()),
                     fmt::arg("assets", task.SceneAssetsXml()), fmt::arg("lights", LightsXml(scene)),
                     fmt::arg("robot", robot.BodyXml(placement.base_pos_w)), fmt::arg("scene", scene),
                     fmt::arg("cameras", CamerasXml(scene)), fmt::arg("actuators", robot.ActuatorXml()),
                     fmt::arg("equality", equality));
}

}  // namespace envs

// The task interface (dm_control's Task, STYLE.md rule 5): a suite file defines the scene, the reward and the
// success test; the robot, its controller and the renderer are separate parts supplied by envs/core and are
// never built inside a task. Hooks run in this fixed order:
//   build:   SceneXml() -> (model compiled with robot + cameras) -> Bind(model)
//   reset:   robot joints set to q0 + noise -> InitializeEpisode(model, data, rng) -> mj_forward
//   step:    controller substeps -> AfterStep(model, data) -> Reward(), Success()
#pragma once

#include <Eigen/Core>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "envs/env.h"

namespace envs {

using Rng = std::mt19937_64;

// Where the robot stands and which arm/controller it uses. Panda + OSC_POSE is the robosuite default.
struct RobotPlacement {
  Eigen::Vector3d base_pos_w{-0.56, 0.0, 0.912};  // link0 position, world, m (robot faces +x)
  std::string robot = "panda";                     // robot model name (envs/core/robots)
  std::string controller = "osc_pose";             // default action space
};

class Task {
 public:
  virtual ~Task() = default;

  // Static description: name, description, horizon, plan, object/region names and labels (ids filled by Bind).
  virtual TaskInfo Info() const = 0;
  // MJCF children of <worldbody> for arena and objects (free objects carry a <freejoint name="...">),
  // compiled with <compiler angle="radian" autolimits="true"/> (joint ranges are radians),
  // plus optional <asset>/<default> content via SceneAssetsXml(). Geom names are used by Bind to resolve ids.
  virtual std::string SceneXml() const = 0;
  virtual std::string SceneAssetsXml() const { return ""; }
  virtual RobotPlacement Placement() const { return {}; }
  // Resolves names to ids once, after compilation; fills ids into `info` (objects' body_id/geom_ids).
  virtual void Bind(const mjModel* model, TaskInfo* info) = 0;
  // Randomizes object poses etc. for a new episode. Every random draw uses `rng`.
  virtual void InitializeEpisode(const mjModel* model, mjData* data, Rng* rng) = 0;
  // Called after the controller's substeps of each env step (bookkeeping such as "object lifted").
  virtual void AfterStep(const mjModel* model, const mjData* data) {}
  // The staged dense reward of the original suite (after PSL's reward_scale).
  virtual double Reward(const mjModel* model, const mjData* data) const = 0;
  // The suite's sparse success test.
  virtual bool Success(const mjModel* model, const mjData* data) const = 0;
  // Articulated-part readings for State::joints (e.g. {"door_hinge", angle}).
  virtual std::map<std::string, double> JointReadings(const mjModel* model, const mjData* data) const { return {}; }
};

}  // namespace envs

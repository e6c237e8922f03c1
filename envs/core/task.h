// The task interface (dm_control's Task): a suite file defines the scene, the reward and the
// success test; the robot (robot.h), its controller and the renderer are separate parts supplied by envs/core and
// are never built inside a task: the task only names them (Placement()). Hooks run in this fixed order:
//   build:   SceneXml() -> (model compiled with robot + cameras) -> Bind(model)
//   reset:   robot joints set to q0 + noise, fingers open (a mocap body put at the hand) ->
//            InitializeEpisode(model, data, rng) -> mj_forward
//   step:    controller substeps -> AfterStep(model, data) -> Reward(), Success()
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "envs/env.h"

namespace envs {

// Which robot the task uses, where it stands and how Step() drives it. Panda + OSC_POSE is the robosuite default.
struct RobotPlacement {
  Eigen::Vector3d base_pos_w{-0.56, 0.0, 0.912};  // the robot's base (Panda: link0), world, m (robot faces +x)
  std::string robot = "panda";                     // robot description: envs::RobotNames() (robot.h)
  std::string controller;                          // Step()'s action space (ControllerFromString); empty: the
                                                   // robot's default (its first controller)
  // The mocap controllers' position box, world, m; unset: the robot's workspace around its base. Meta-World
  // tasks set their hand bounds here.
  std::optional<Eigen::AlignedBox3d> mocap_box_w;
};

// Physics settings and control timing: one env step = substeps_per_step physics steps of timestep_s each.
// The defaults are robosuite's (2 ms, 25 substeps: 20 Hz control, MuJoCo's default solver settings).
struct PhysicsOptions {
  double timestep_s = 0.002;
  int substeps_per_step = 25;
  bool elliptic_cones = false;  // false: MuJoCo's default pyramidal friction cones
  int solver_iterations = 0;    // 0: MuJoCo's default (100)
  double solver_tolerance = 0;  // 0: MuJoCo's default (1e-8)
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
  virtual PhysicsOptions Physics() const { return {}; }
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

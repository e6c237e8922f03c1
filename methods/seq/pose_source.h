// Where Seq's positions come from (seq.pose): `oracle` reads the simulator (body origins, sites, region boxes);
// `vision` renders two fixed RGB-D views with segmentation and runs vision::EstimateScene (App. D.2). Both give
// clean positions; the pose-noise layer (vision/pose_noise.h) is applied by the caller.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "envs/env.h"
#include "methods/vision/scene_estimate.h"

namespace methods::seq {

// The fixed views and the estimator. Defaults measured with `psl-harness bench pose` (methods/vision/README.md): the
// official code pairs agentview with sideview or birdview; the union of the three and the bounding-box centre
// keep the visible-surface bias of the paper's mean below 1 cm on the robosuite objects.
struct VisionViews {
  std::vector<std::string> cameras = {"agentview", "sideview", "birdview"};
  int width = 256;
  int height = 256;
  vision::VisionConfig estimate = BoxCenterConfig();
  // The box centre of an object's points is the centre of its shape, which is not its body origin for an
  // asymmetric object (a nut's box spans ring and handle; its origin is the ring centre). When true, the
  // estimate is moved by the offset from the shape's box centre to the body origin, computed from the object's
  // model geometry at its simulator orientation (vision mode already takes orientation from the simulator, as
  // the official code does). Only with kBoxCenter, for objects that move (free or hinged: the door); zero for
  // symmetric objects.
  bool model_center_offset = true;
  static vision::VisionConfig BoxCenterConfig() {
    vision::VisionConfig c;
    c.estimator = vision::PositionEstimator::kBoxCenter;
    return c;
  }
};

// One snapshot of the scene as Seq sees it.
struct SceneSnapshot {
  std::vector<std::optional<Eigen::Vector3d>> object_pos_w;  // per TaskInfo object; nullopt: not seen (vision)
  vision::LabelledCloud cloud;                               // robot-free scene cloud (vision only; empty in oracle)
};

// Renders the views (depth + segmentation) and estimates every object's position: RenderViews, then
// SnapshotFromFrames. Throws std::invalid_argument for a camera the task cannot render.
SceneSnapshot VisionSnapshot(envs::Env& env, const VisionViews& views);
// The views' depth + segmentation frames, rendered now.
std::vector<envs::Frame> RenderViews(envs::Env& env, const VisionViews& views);
// Every object's position (and the robot-free cloud) from frames RenderViews made for `views` at the env's state.
SceneSnapshot SnapshotFromFrames(const envs::Env& env, const std::vector<envs::Frame>& frames, const VisionViews& views);
// Only the objects that move (ObjectMoves), each from its own points (vision::EstimateObjects + the model offset):
// positions (nullopt for fixed objects and the unseen) and a cloud of their points, labelled, without the scene.
SceneSnapshot MovingObjectsFromFrames(const envs::Env& env, const std::vector<envs::Frame>& frames,
                                      const VisionViews& views);
// One object's position from frames RenderViews made for `views` (vision::EstimateObject + the model offset);
// nullopt when it is not seen.
std::optional<Eigen::Vector3d> ObjectFromFrames(const envs::Env& env, const std::vector<envs::Frame>& frames,
                                                const VisionViews& views, int object);
// Sim truth: the origin of each object's body (world frame).
SceneSnapshot OracleSnapshot(const envs::Env& env);

// Position of a site by name from the simulator, or nullopt when the model has no such site.
std::optional<Eigen::Vector3d> SitePosition(const envs::Env& env, const std::string& site);
// Origin of a TaskInfo object's body from the simulator.
Eigen::Vector3d BodyPosition(const envs::Env& env, int object_index);
// A region's centre now: RegionInfo::center_w, with x, y from its object's body when the region follows it
// (privileged, like the static centres of bins and pegs).
Eigen::Vector3d RegionCenter(const envs::Env& env, int region_index);
// True for objects that move (free, or hinged like a door or its latch): vision estimates them as their body
// origin. Fixed bins and pegs are estimated as seen and compared with their region.
bool ObjectMoves(const envs::Env& env, int object_index);
// World-frame offset from the body origin of a TaskInfo object to the centre of the axis-aligned box around its
// collision geoms at the current simulator pose (box, sphere, capsule, cylinder, ellipsoid bounds).
Eigen::Vector3d ShapeCenterOffset(const envs::Env& env, int object_index);
// Yaw of a TaskInfo object's body about world z (from the simulator; both pose modes, as the official code).
double BodyYaw(const envs::Env& env, int object_index);

}  // namespace methods::seq

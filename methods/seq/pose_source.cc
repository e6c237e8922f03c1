#include "methods/seq/pose_source.h"

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <stdexcept>

#include <fmt/format.h>

#include "methods/seq/target.h"

namespace methods::seq {

SceneSnapshot VisionSnapshot(envs::Env& env, const VisionViews& views) {
  return SnapshotFromFrames(env, RenderViews(env, views), views);
}

std::vector<envs::Frame> RenderViews(envs::Env& env, const VisionViews& views) {
  std::vector<envs::Frame> frames;
  for (const std::string& camera : views.cameras) {
    envs::CameraRequest request{camera, views.width, views.height, /*rgb=*/false, /*depth=*/true, /*seg=*/true};
    frames.push_back(env.Render(request));
  }
  return frames;
}

namespace {

// The box centre of a moving object's points, moved to its body origin (VisionViews::model_center_offset).
void ToBodyOrigin(const envs::Env& env, const VisionViews& views, int object, std::optional<Eigen::Vector3d>* p) {
  if (*p && views.model_center_offset && views.estimate.estimator == vision::PositionEstimator::kBoxCenter &&
      ObjectMoves(env, object))
    **p -= ShapeCenterOffset(env, object);
}

}  // namespace

SceneSnapshot SnapshotFromFrames(const envs::Env& env, const std::vector<envs::Frame>& frames, const VisionViews& views) {
  const int n = static_cast<int>(env.task().objects.size());
  vision::SceneEstimate estimate = vision::EstimateScene(frames, n, views.estimate);
  // Objects that move (free or hinged) are estimated as their body origin; fixed bins and pegs as seen.
  for (int i = 0; i < n; ++i) ToBodyOrigin(env, views, i, &estimate.object_pos_w[i]);
  return {std::move(estimate.object_pos_w), std::move(estimate.scene)};
}

SceneSnapshot MovingObjectsFromFrames(const envs::Env& env, const std::vector<envs::Frame>& frames,
                                      const VisionViews& views) {
  const int n = static_cast<int>(env.task().objects.size());
  std::vector<int> moving;
  for (int i = 0; i < n; ++i)
    if (ObjectMoves(env, i)) moving.push_back(i);
  vision::SceneEstimate estimate = vision::EstimateObjects(frames, n, moving, views.estimate);
  for (const int i : moving) ToBodyOrigin(env, views, i, &estimate.object_pos_w[i]);
  return {std::move(estimate.object_pos_w), std::move(estimate.scene)};
}

std::optional<Eigen::Vector3d> ObjectFromFrames(const envs::Env& env, const std::vector<envs::Frame>& frames,
                                                const VisionViews& views, int object) {
  std::optional<Eigen::Vector3d> p = vision::EstimateObject(frames, object, views.estimate);
  ToBodyOrigin(env, views, object, &p);
  return p;
}

SceneSnapshot OracleSnapshot(const envs::Env& env) {
  SceneSnapshot snap;
  for (size_t i = 0; i < env.task().objects.size(); ++i) snap.object_pos_w.push_back(BodyPosition(env, static_cast<int>(i)));
  return snap;
}

std::optional<Eigen::Vector3d> SitePosition(const envs::Env& env, const std::string& site) {
  const int id = mj_name2id(env.model(), mjOBJ_SITE, site.c_str());
  if (id < 0) return std::nullopt;
  return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(env.data()->site_xpos + 3 * id));
}

Eigen::Vector3d BodyPosition(const envs::Env& env, int object_index) {
  const int body = env.task().objects.at(object_index).body_id;
  if (body < 0)
    throw std::logic_error(fmt::format("task {}: object '{}' has no body id", env.task().name,
                                       env.task().objects.at(object_index).name));
  return Eigen::Map<const Eigen::Vector3d>(env.data()->xpos + 3 * body);
}

Eigen::Vector3d RegionCenter(const envs::Env& env, int region_index) {
  const envs::RegionInfo& region = env.task().regions.at(region_index);
  Eigen::Vector3d c = region.center_w;
  if (region.follows_object && region.object_index >= 0) c.head<2>() = BodyPosition(env, region.object_index).head<2>();
  return c;
}

bool ObjectMoves(const envs::Env& env, int object_index) {
  const envs::ObjectInfo& object = env.task().objects.at(object_index);
  return object.movable || (object.body_id >= 0 && env.model()->body_jntnum[object.body_id] > 0);
}

Eigen::Vector3d ShapeCenterOffset(const envs::Env& env, int object_index) {
  const mjModel* m = env.model();
  const mjData* d = env.data();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (int g : env.task().objects.at(object_index).geom_ids) {
    const mjtNum* s = m->geom_size + 3 * g;
    Eigen::Vector3d half;  // half extents in the geom frame
    switch (m->geom_type[g]) {
      case mjGEOM_BOX: case mjGEOM_ELLIPSOID: half = {s[0], s[1], s[2]}; break;
      case mjGEOM_SPHERE: half = Eigen::Vector3d::Constant(s[0]); break;
      case mjGEOM_CAPSULE: half = {s[0], s[0], s[0] + s[1]}; break;
      case mjGEOM_CYLINDER: half = {s[0], s[0], s[1]}; break;
      default: continue;  // planes, meshes, height fields: no movable object here uses them
    }
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * g);
    const Eigen::Vector3d extent = rot.cwiseAbs() * half;  // world half extents of the rotated box
    const Eigen::Vector3d center = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
    lo = lo.cwiseMin(center - extent);
    hi = hi.cwiseMax(center + extent);
  }
  if (lo.x() > hi.x()) return Eigen::Vector3d::Zero();
  return 0.5 * (lo + hi) - BodyPosition(env, object_index);
}

double BodyYaw(const envs::Env& env, int object_index) {
  const int body = env.task().objects.at(object_index).body_id;
  const mjtNum* q = env.data()->xquat + 4 * body;
  return YawOf(Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
}

}  // namespace methods::seq

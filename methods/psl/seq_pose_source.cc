#include "methods/psl/seq_pose_source.h"

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <stdexcept>

#include <fmt/format.h>

#include "methods/psl/seq_target.h"

namespace methods::psl {

SceneSnapshot VisionSnapshot(envs::Env& env, const VisionViews& views) {
  std::vector<envs::Frame> frames;
  for (const std::string& camera : views.cameras) {
    envs::CameraRequest request{camera, views.width, views.height, /*rgb=*/false, /*depth=*/true, /*seg=*/true};
    frames.push_back(env.Render(request));
  }
  const int n = static_cast<int>(env.task().objects.size());
  vision::SceneEstimate estimate = vision::EstimateScene(frames, n, views.estimate);
  return {std::move(estimate.object_pos_w), std::move(estimate.scene)};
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

double BodyYaw(const envs::Env& env, int object_index) {
  const int body = env.task().objects.at(object_index).body_id;
  const mjtNum* q = env.data()->xquat + 4 * body;
  return YawOf(Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
}

}  // namespace methods::psl

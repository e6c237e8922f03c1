#include "methods/vision/depth_cloud.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace vision {

Eigen::Vector3d PixelToCamera(const Eigen::Matrix3d& K, double u, double v, double z) {
  const double x = (u - K(0, 2) - K(0, 1) * (v - K(1, 2)) / K(1, 1)) / K(0, 0);
  const double y = (v - K(1, 2)) / K(1, 1);
  return {x * z, y * z, z};
}

void RequireDepth(const envs::Frame& frame) {
  if (frame.depth_m.empty())
    throw std::invalid_argument(fmt::format("vision::BackProject: camera '{}' frame has no depth (request depth=true)",
                                            frame.camera));
  if (static_cast<int>(frame.depth_m.size()) != frame.width * frame.height)
    throw std::invalid_argument(fmt::format("vision::BackProject: camera '{}' depth has {} pixels, expected {}x{}",
                                            frame.camera, frame.depth_m.size(), frame.width, frame.height));
}

Points BackProject(const envs::Frame& frame, const Mask* mask, double max_depth_m) {
  const int w = frame.width, h = frame.height;
  RequireDepth(frame);
  if (mask && (mask->width != w || mask->height != h))
    throw std::invalid_argument(fmt::format("vision::BackProject: mask is {}x{}, camera '{}' frame is {}x{}",
                                            mask->width, mask->height, frame.camera, w, h));
  Points points;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (mask && !mask->pixels[v * w + u]) continue;
      if (const std::optional<Eigen::Vector3d> p = PixelPoint(frame, u, v, max_depth_m)) points.push_back(*p);
    }
  }
  return points;
}

std::optional<Eigen::Vector3d> PixelPoint(const envs::Frame& frame, int u, int v, double max_depth_m) {
  const double z = frame.depth_m[static_cast<size_t>(v) * frame.width + u];
  if (!std::isfinite(z) || z <= 0 || z >= max_depth_m) return std::nullopt;
  return frame.T_world_cam * PixelToCamera(frame.K, u, v, z);
}

Eigen::Vector3d Centroid(const Points& points) {
  if (points.empty()) throw std::invalid_argument("vision::Centroid: empty point set");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

}  // namespace vision

// A ray-cast synthetic RGB-D frame for the vision tests: a camera above a table plane z = 0.8 looking down at a
// sphere (object 0). Depth and segmentation are exact, so back-projection can be checked to the millimetre.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "envs/env.h"

namespace vision_test {

struct SyntheticScene {
  Eigen::Vector3d sphere_center{0.05, -0.02, 0.83};  // world, m
  double sphere_radius = 0.03;                        // m
  double table_z = 0.8;                               // m
  Eigen::Vector2d robot_box_x{-0.30, -0.20};          // a robot "link": a vertical slab over this x range
};

// Camera at `eye` looking at `target`, OpenCV axes (x right, y down, z forward).
inline Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

// Renders the scene by ray casting each pixel centre (the convention of envs/core/renderer.cc).
inline envs::Frame RenderSynthetic(const SyntheticScene& scene, const Eigen::Isometry3d& T_world_cam, int w, int h) {
  envs::Frame f;
  f.camera = "synthetic";
  f.width = w;
  f.height = h;
  f.K << 0.9 * w, 0, 0.5 * (w - 1), 0, 0.9 * w, 0.5 * (h - 1), 0, 0, 1;  // pixel centres at integers
  f.T_world_cam = T_world_cam;
  f.depth_m.assign(w * h, 0.f);
  f.seg.assign(w * h, -1);
  const Eigen::Vector3d o = T_world_cam.translation();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d ray_cam((u - f.K(0, 2)) / f.K(0, 0), (v - f.K(1, 2)) / f.K(1, 1), 1.0);
      const Eigen::Vector3d d = T_world_cam.linear() * ray_cam;  // z-depth = parameter t along this ray
      double best = 1e9;
      int id = -1;
      if (d.z() < 0) {  // table plane
        const double t = (scene.table_z - o.z()) / d.z();
        const Eigen::Vector3d p = o + t * d;
        if (t > 0) {
          best = t;
          id = (p.x() > scene.robot_box_x[0] && p.x() < scene.robot_box_x[1]) ? envs::kSegRobot : -1;
        }
      }
      const Eigen::Vector3d oc = o - scene.sphere_center;  // sphere: |o + t d - c| = r
      const double a = d.squaredNorm(), b = 2 * oc.dot(d), c = oc.squaredNorm() - scene.sphere_radius * scene.sphere_radius;
      const double disc = b * b - 4 * a * c;
      if (disc >= 0) {
        const double t = (-b - std::sqrt(disc)) / (2 * a);
        if (t > 0 && t < best) {
          best = t;
          id = 0;
        }
      }
      if (best < 1e9) {
        f.depth_m[v * w + u] = static_cast<float>(best);
        f.seg[v * w + u] = id;
      }
    }
  }
  return f;
}

}  // namespace vision_test

// Offscreen OSMesa renderer (the only GL backend in the binary; never link libEGL): RGB uint8, metric depth,
// per-pixel segmentation mapped to TaskInfo object indices, pinhole intrinsics and the OpenCV-convention camera
// pose of env.h. Observation settings: no shadows, reflections, skybox or MSAA (2-15x faster: envs/README.md, "Renderer").
// One Renderer per Env (per thread); its GL context is created on the first Render call.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "envs/env.h"

namespace envs {

class Renderer {
 public:
  // seg_of_geom: one segmentation id per model geom (object index, kSegRobot or -1). `model` must outlive the
  // renderer; its vis.global.offwidth/offheight grow when a larger frame is requested.
  Renderer(mjModel* model, std::vector<int32_t> seg_of_geom);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders `request` from the state in `data` (positions as left by mj_step1/mj_forward). Throws
  // std::invalid_argument for an unknown camera or a size outside [1, 2048].
  Frame Render(mjData* data, const CameraRequest& request);

  struct Gl;  // GL state (OSMesa context, mjvScene, mjrContext); defined in renderer.cc

 private:
  mjModel* model_;
  std::vector<int32_t> seg_of_geom_;
  std::unique_ptr<Gl> gl_;
};

// Pinhole intrinsics of a MuJoCo camera with vertical field of view fovy_deg rendered at width x height
// (square pixels; principal point at the image centre in pixel-index coordinates).
Eigen::Matrix3d IntrinsicsFromFovy(double fovy_deg, int width, int height);
// World-from-camera pose in the OpenCV convention (x right, y down, z forward) of MuJoCo camera `cam_id`.
Eigen::Isometry3d CameraPoseOpenCv(const mjData* data, int cam_id);
// Metric z-depth from a [0,1] OpenGL depth-buffer value (envs/README.md, "Renderer").
double LinearizeDepth(double buffer_depth, double near_m, double far_m);

}  // namespace envs

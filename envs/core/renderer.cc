#include "envs/core/renderer.h"

#include <GL/osmesa.h>
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace envs {

struct Renderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window;  // OSMesa's default framebuffer; MuJoCo draws into its own offscreen FBO
  mjvScene scene;
  mjvOption option;
  mjrContext con;
  bool con_made = false;
  std::vector<unsigned char> rgb;  // bottom-up scratch
  std::vector<float> depth;        // bottom-up scratch
  std::vector<int32_t> seg_of_segid;
};

namespace {

constexpr int kWindowSize = 16;
constexpr int kMaxSize = 2048;

void MakeCurrent(Renderer::Gl* gl) {
  if (!OSMesaMakeCurrent(gl->context, gl->window.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

void SetObservationFlags(mjvScene* scene, bool segmentation) {
  scene->flags[mjRND_SHADOW] = 0;
  scene->flags[mjRND_REFLECTION] = 0;
  scene->flags[mjRND_SKYBOX] = 0;
  scene->flags[mjRND_FOG] = 0;
  scene->flags[mjRND_HAZE] = 0;
  scene->flags[mjRND_SEGMENT] = segmentation ? 1 : 0;
  scene->flags[mjRND_IDCOLOR] = segmentation ? 1 : 0;
}

template <typename T>
void FlipRowsInto(const std::vector<T>& bottom_up, int width, int height, int channels, std::vector<T>* out) {
  out->resize(static_cast<size_t>(width) * height * channels);
  const size_t row = static_cast<size_t>(width) * channels;
  for (int r = 0; r < height; ++r) {
    std::copy_n(bottom_up.data() + (height - 1 - r) * row, row, out->data() + r * row);
  }
}

}  // namespace

Renderer::Renderer(mjModel* model, std::vector<int32_t> seg_of_geom)
    : model_(model), seg_of_geom_(std::move(seg_of_geom)) {}

Renderer::~Renderer() {
  if (!gl_) return;
  if (gl_->con_made) {
    OSMesaMakeCurrent(gl_->context, gl_->window.data(), GL_UNSIGNED_BYTE, kWindowSize, kWindowSize);
    mjr_freeContext(&gl_->con);
  }
  mjv_freeScene(&gl_->scene);
  OSMesaDestroyContext(gl_->context);
}

// Creates (or regrows) the GL context so its offscreen buffer holds width x height.
static void EnsureContext(mjModel* model, std::unique_ptr<Renderer::Gl>* gl_ptr, int width, int height) {
  if (!*gl_ptr) {
    // Rasterize in the calling thread: on 2 shared cores llvmpipe's worker threads only add overhead.
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    auto gl = std::make_unique<Renderer::Gl>();
    gl->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (gl->context == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
    gl->window.assign(kWindowSize * kWindowSize * 4, 0);
    mjv_defaultScene(&gl->scene);
    mjv_makeScene(model, &gl->scene, model->ngeom + 200);
    mjv_defaultOption(&gl->option);
    mjr_defaultContext(&gl->con);
    *gl_ptr = std::move(gl);
  }
  Renderer::Gl* gl = gl_ptr->get();
  MakeCurrent(gl);
  if (gl->con_made && gl->con.offWidth >= width && gl->con.offHeight >= height) return;
  if (gl->con_made) mjr_freeContext(&gl->con);
  model->vis.global.offwidth = std::max(model->vis.global.offwidth, width);
  model->vis.global.offheight = std::max(model->vis.global.offheight, height);
  mjr_makeContext(model, &gl->con, mjFONTSCALE_100);
  gl->con_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &gl->con);
  if (gl->con.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo offscreen buffer unavailable");
}

// The depth buffer just read into gl->depth, as metric depth into `frame`.
static void StoreDepth(const mjModel* model, Renderer::Gl* gl, int w, int h, Frame* frame) {
  const double near_m = model->vis.map.znear * model->stat.extent;
  const double far_m = model->vis.map.zfar * model->stat.extent;
  for (float& z : gl->depth) z = static_cast<float>(LinearizeDepth(z, near_m, far_m));
  FlipRowsInto(gl->depth, w, h, 1, &frame->depth_m);
}

// Colour pass: RGB and/or metric depth into `frame`.
static void RenderColorDepth(const mjModel* model, Renderer::Gl* gl, const mjrRect& viewport, bool rgb, bool depth,
                             Frame* frame) {
  const int w = viewport.width, h = viewport.height;
  SetObservationFlags(&gl->scene, false);
  mjr_render(viewport, &gl->scene, &gl->con);
  gl->rgb.resize(static_cast<size_t>(w) * h * 3);
  gl->depth.resize(static_cast<size_t>(w) * h);
  mjr_readPixels(rgb ? gl->rgb.data() : nullptr, depth ? gl->depth.data() : nullptr, viewport, &gl->con);
  if (rgb) FlipRowsInto(gl->rgb, w, h, 3, &frame->rgb);
  if (depth) StoreDepth(model, gl, w, h, frame);
}

// Segmentation pass: every visual geom is drawn flat in colour segid+1 (0 = background), then mapped through
// the scene's geom list to model geoms and on to segmentation ids.
// With `depth`, the same pass's depth buffer gives the metric depth too (the geometry and the depth test are the
// colour pass's, so the values are the same: RendererTest.DepthFromTheSegmentationPassEqualsTheColourPass).
static void RenderSegmentation(const mjModel* model, const std::vector<int32_t>& seg_of_geom, Renderer::Gl* gl,
                               const mjrRect& viewport, bool depth, Frame* frame) {
  const int w = viewport.width, h = viewport.height;
  gl->seg_of_segid.assign(gl->scene.ngeom + 1, -1);
  for (int i = 0; i < gl->scene.ngeom; ++i) {
    const mjvGeom& g = gl->scene.geoms[i];
    if (g.segid < 0 || g.segid >= gl->scene.ngeom) continue;
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0) gl->seg_of_segid[g.segid + 1] = seg_of_geom[g.objid];
  }
  SetObservationFlags(&gl->scene, true);
  mjr_render(viewport, &gl->scene, &gl->con);
  SetObservationFlags(&gl->scene, false);
  gl->rgb.resize(static_cast<size_t>(w) * h * 3);
  gl->depth.resize(static_cast<size_t>(w) * h);
  mjr_readPixels(gl->rgb.data(), depth ? gl->depth.data() : nullptr, viewport, &gl->con);
  if (depth) StoreDepth(model, gl, w, h, frame);
  std::vector<int32_t> ids(static_cast<size_t>(w) * h);
  for (size_t p = 0; p < ids.size(); ++p) {
    const int color = gl->rgb[3 * p] | (gl->rgb[3 * p + 1] << 8) | (gl->rgb[3 * p + 2] << 16);
    ids[p] = color > 0 && color < static_cast<int>(gl->seg_of_segid.size()) ? gl->seg_of_segid[color] : -1;
  }
  FlipRowsInto(ids, w, h, 1, &frame->seg);
}

Frame Renderer::Render(mjData* data, const CameraRequest& request) {
  const int cam_id = mj_name2id(model_, mjOBJ_CAMERA, request.camera.c_str());
  if (cam_id < 0) throw std::invalid_argument(fmt::format("unknown camera '{}'", request.camera));
  if (request.width < 1 || request.height < 1 || request.width > kMaxSize || request.height > kMaxSize) {
    throw std::invalid_argument(fmt::format("camera '{}': image size {}x{} outside [1, {}]", request.camera,
                                            request.width, request.height, kMaxSize));
  }
  EnsureContext(model_, &gl_, request.width, request.height);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = cam_id;
  mjv_updateScene(model_, data, &gl_->option, nullptr, &cam, mjCAT_ALL, &gl_->scene);

  Frame frame;
  frame.camera = request.camera;
  frame.width = request.width;
  frame.height = request.height;
  frame.K = IntrinsicsFromFovy(model_->cam_fovy[cam_id], request.width, request.height);
  frame.T_world_cam = CameraPoseOpenCv(data, cam_id);
  const mjrRect viewport = {0, 0, request.width, request.height};
  // Depth with segmentation and no RGB (the vision estimate's request) comes from the segmentation pass alone.
  const bool depth_from_seg = request.seg && request.depth && !request.rgb;
  if (request.rgb || (request.depth && !depth_from_seg))
    RenderColorDepth(model_, gl_.get(), viewport, request.rgb, request.depth, &frame);
  if (request.seg) RenderSegmentation(model_, seg_of_geom_, gl_.get(), viewport, depth_from_seg, &frame);
  return frame;
}

Eigen::Matrix3d IntrinsicsFromFovy(double fovy_deg, int width, int height) {
  const double f = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  k(0, 0) = f;
  k(1, 1) = f;
  k(0, 2) = 0.5 * (width - 1);
  k(1, 2) = 0.5 * (height - 1);
  return k;
}

Eigen::Isometry3d CameraPoseOpenCv(const mjData* data, int cam_id) {
  // MuJoCo cameras look along -z with y up; OpenCV looks along +z with y down: flip the y and z axes.
  const Eigen::Matrix3d r_mj = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->cam_xmat + 9 * cam_id);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r_mj * Eigen::Vector3d(1, -1, -1).asDiagonal();
  t.translation() = Eigen::Map<const Eigen::Vector3d>(data->cam_xpos + 3 * cam_id);
  return t;
}

double LinearizeDepth(double buffer_depth, double near_m, double far_m) {
  return near_m / (1.0 - buffer_depth * (1.0 - near_m / far_m));
}

}  // namespace envs

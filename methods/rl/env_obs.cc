#include "methods/rl/env_obs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace methods::rl {

void AppendPose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, std::vector<float>* out) {
  for (int i = 0; i < 3; ++i) out->push_back(static_cast<float>(p[i]));
  const double s = q.w() < 0 ? -1.0 : 1.0;
  for (double v : {q.w(), q.x(), q.y(), q.z()}) out->push_back(static_cast<float>(s * v));
}

void AppendProprio(const envs::Obs& obs, std::vector<float>* out) {
  AppendPose(obs.ee_pos_w, obs.ee_quat_w, out);
  out->push_back(static_cast<float>(obs.gripper_opening));
  for (int i = 0; i < 7; ++i) out->push_back(i < obs.joint_pos.size() ? static_cast<float>(obs.joint_pos[i]) : 0.f);
  for (int i = 0; i < 7; ++i) out->push_back(i < obs.joint_vel.size() ? static_cast<float>(obs.joint_vel[i]) : 0.f);
}

int GlobalStateDim(const envs::TaskInfo& task, const envs::State& state) {
  return static_cast<int>(7 * task.objects.size() + state.joints.size()) + kProprioDim;
}

std::vector<float> GlobalState(const envs::State& state, const envs::Obs& obs) {
  std::vector<float> out;
  for (const auto& o : state.objects) AppendPose(o.pos_w, o.quat_w, &out);
  for (const auto& [name, value] : state.joints) out.push_back(static_cast<float>(value));
  AppendProprio(obs, &out);
  return out;
}

int GlobalLocalStateDim(const envs::TaskInfo& task, const envs::State& state) {
  return GlobalStateDim(task, state) + static_cast<int>(7 * task.objects.size());
}

std::vector<float> GlobalLocalState(const envs::State& state, const envs::Obs& obs) {
  std::vector<float> out = GlobalState(state, obs);
  const Eigen::Quaterniond q_ee = obs.ee_quat_w.normalized();
  for (const auto& o : state.objects)
    AppendPose(q_ee.conjugate() * (o.pos_w - obs.ee_pos_w), q_ee.conjugate() * o.quat_w.normalized(), &out);
  return out;
}

std::string CameraForView(const std::string& view, const envs::TaskInfo& task) {
  std::string cam;
  if (view == "wrist") cam = "eye_in_hand";
  else if (view == "fixed") cam = "agentview";
  else throw std::invalid_argument(fmt::format("unknown camera view '{}' (valid: wrist, fixed)", view));
  if (std::find(task.cameras.begin(), task.cameras.end(), cam) == task.cameras.end())
    throw std::invalid_argument(fmt::format("task {} has no camera '{}' for view '{}'", task.name, cam, view));
  return cam;
}

std::vector<std::string> CamerasForObs(const std::string& obs_name, const envs::TaskInfo& task) {
  if (obs_name.rfind("state", 0) == 0) return {};
  std::vector<std::string> cams;
  std::stringstream ss(obs_name);
  std::string view;
  while (std::getline(ss, view, '+')) cams.push_back(CameraForView(view, task));
  return cams;
}

std::vector<uint8_t> CameraFrame(const envs::Obs& obs, const std::vector<std::string>& cameras, const ObsSpec& spec) {
  const int n = static_cast<int>(cameras.size());
  std::vector<uint8_t> out(spec.frame_bytes());
  const int64_t pixels = int64_t{spec.height} * spec.width;
  for (int c = 0; c < n; ++c) {
    auto it = obs.frames.find(cameras[c]);
    if (it == obs.frames.end() || it->second.rgb.empty())
      throw std::runtime_error(fmt::format("observation has no RGB frame from camera '{}'", cameras[c]));
    const envs::Frame& f = it->second;
    if (f.height != spec.height || f.width != spec.width)
      throw std::runtime_error(fmt::format("camera '{}' frame is {}x{}, expected {}x{}", cameras[c], f.height,
                                           f.width, spec.height, spec.width));
    for (int64_t p = 0; p < pixels; ++p) std::memcpy(&out[(p * n + c) * 3], &f.rgb[p * 3], 3);
  }
  return out;
}

ObsSpec PixelSpec(int cameras, int image_size, int frame_stack) {
  return ObsSpec{0, image_size, image_size, 3 * cameras, frame_stack};
}

void RequestCameras(envs::Env* env, const std::vector<std::string>& cameras, int image_size) {
  std::vector<envs::CameraRequest> req;
  for (const auto& c : cameras) req.push_back({c, image_size, image_size, true, false, false});
  env->SetObservationCameras(req);
}

}  // namespace methods::rl

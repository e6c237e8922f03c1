// Observation builders from the Env API shared by the DrQ-v2 methods: proprioception, the global state
// (every object's world pose), camera frames as uint8 HWC, and the camera names behind the view names.
#pragma once

#include <string>
#include <vector>

#include "envs/env.h"
#include "methods/rl/obs_spec.h"

namespace methods::rl {

// 22 floats: ee position (3, world, m), ee quaternion (4, w >= 0), gripper opening (1, m), arm joints (7, rad),
// arm joint velocities (7, rad/s).
constexpr int kProprioDim = 22;
void AppendProprio(const envs::Obs& obs, std::vector<float>* out);

// Appends a position and a quaternion (sign fixed to w >= 0, so equal rotations give equal inputs).
void AppendPose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, std::vector<float>* out);

// state_global: every object's world pose (7 each), articulated joint readings, then proprioception.
int GlobalStateDim(const envs::TaskInfo& task, const envs::State& state);
std::vector<float> GlobalState(const envs::State& state, const envs::Obs& obs);

// state_global+local: state_global, then every object's pose in the end-effector site frame (7 each). The state
// analog of adding the wrist camera to the fixed one (paper Fig. C.5): what the wrist sees is where the objects
// are relative to the hand.
int GlobalLocalStateDim(const envs::TaskInfo& task, const envs::State& state);
std::vector<float> GlobalLocalState(const envs::State& state, const envs::Obs& obs);

// "wrist" -> "eye_in_hand", "fixed" -> "agentview"; throws std::invalid_argument for other views or
// when the task cannot render the camera.
std::string CameraForView(const std::string& view, const envs::TaskInfo& task);
// Cameras of a pixel observation name such as "wrist", "fixed" or "wrist+fixed" (empty for state names).
std::vector<std::string> CamerasForObs(const std::string& obs_name, const envs::TaskInfo& task);

// The requested cameras' RGB side by side on the channel axis (H x W x 3*cameras). Throws std::runtime_error
// naming the camera when obs lacks it or its size differs from spec.
std::vector<uint8_t> CameraFrame(const envs::Obs& obs, const std::vector<std::string>& cameras, const ObsSpec& spec);

// Pixel spec of `cameras` at image_size x image_size with frame_stack frames.
ObsSpec PixelSpec(int cameras, int image_size, int frame_stack);

// Asks env to render `cameras` (RGB, image_size^2) with every Obs from now on.
void RequestCameras(envs::Env* env, const std::vector<std::string>& cameras, int image_size);

}  // namespace methods::rl

// `psl-harness render --task T --camera C [--seed S] [--width W --height H] [--steps N] --out F.png`: renders one
// camera (or `all`) after Reset(seed) and N zero-action steps, and writes F.png (RGB), F_depth.png (metric depth,
// colour-mapped, near = warm) and F_seg.png (segmentation: robot grey, objects by index, arena black).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "envs/core/table_cube_task.h"
#include "harness/cli/cli.h"

namespace harness::cli {
namespace {

struct RenderOptions {
  std::string task;
  std::string camera = "agentview";
  uint64_t seed = 0;
  int width = 256;
  int height = 256;
  int steps = 0;
  std::string out;
};

std::string WithSuffix(const std::filesystem::path& out, const std::string& suffix) {
  return (out.parent_path() / (out.stem().string() + suffix + out.extension().string())).string();
}

void Write(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error(fmt::format("cannot write image '{}'", path));
  fmt::print("wrote {}\n", path);
}

cv::Mat RgbImage(const envs::Frame& f) {
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Depth scaled between the nearest pixel and the farthest pixel closer than 10 m (the far plane is background).
cv::Mat DepthImage(const envs::Frame& f) {
  float lo = 1e9f, hi = 0.f;
  for (float z : f.depth_m) {
    if (z < 10.f) lo = std::min(lo, z), hi = std::max(hi, z);
  }
  cv::Mat gray(f.height, f.width, CV_8UC1);
  for (size_t i = 0; i < f.depth_m.size(); ++i) {
    const float t = hi > lo ? std::clamp((f.depth_m[i] - lo) / (hi - lo), 0.f, 1.f) : 0.f;
    gray.data[i] = static_cast<uint8_t>(255.f * (1.f - t));
  }
  cv::Mat colour;
  cv::applyColorMap(gray, colour, cv::COLORMAP_JET);
  return colour;
}

cv::Mat SegImage(const envs::Frame& f) {
  static const cv::Vec3b kPalette[] = {{40, 40, 230}, {40, 200, 40}, {230, 120, 30}, {30, 200, 230},
                                       {200, 40, 200}, {230, 230, 40}, {120, 60, 200}, {60, 140, 90}};
  cv::Mat image(f.height, f.width, CV_8UC3);
  for (size_t i = 0; i < f.seg.size(); ++i) {
    const int id = f.seg[i];
    image.at<cv::Vec3b>(static_cast<int>(i)) =
        id == envs::kSegRobot ? cv::Vec3b(160, 160, 160) : id < 0 ? cv::Vec3b(0, 0, 0) : kPalette[id % 8];
  }
  return image;
}

void RunRender(const RenderOptions& o) {
  std::unique_ptr<envs::Env> env;
  try {
    env = envs::MakeEnvOrCoreTask(o.task);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  env->Reset(o.seed);
  for (int t = 0; t < o.steps; ++t) env->Step(Eigen::VectorXd::Zero(env->task().action_dim));
  std::vector<std::string> cameras = {o.camera};
  if (o.camera == "all") cameras = env->task().cameras;
  for (const auto& cam : cameras) {
    envs::Frame f;
    try {
      f = env->Render({cam, o.width, o.height, true, true, true});
    } catch (const std::invalid_argument& e) {
      throw UsageError(fmt::format("{} (task {} has: {})", e.what(), o.task, fmt::join(env->task().cameras, ", ")));
    }
    const std::filesystem::path out = cameras.size() > 1 ? WithSuffix(o.out, "_" + cam) : o.out;
    Write(out.string(), RgbImage(f));
    Write(WithSuffix(out, "_depth"), DepthImage(f));
    Write(WithSuffix(out, "_seg"), SegImage(f));
  }
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto opts = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "render RGB, depth and segmentation images of a task's camera");
  cmd->add_option("--task", opts->task, "task name (psl-harness list tasks, or Core-TableCube, Core-TableCube-FreeHand)")
      ->required();
  cmd->add_option("--camera", opts->camera, "camera name, or 'all'");
  cmd->add_option("--seed", opts->seed, "reset seed");
  cmd->add_option("--width", opts->width, "image width, px")->check(CLI::Range(1, 2048));
  cmd->add_option("--height", opts->height, "image height, px")->check(CLI::Range(1, 2048));
  cmd->add_option("--steps", opts->steps, "zero-action env steps before rendering")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", opts->out, "output PNG (depth and seg get _depth/_seg suffixes)")->required();
  cmd->callback([opts] { RunRender(*opts); });
}

}  // namespace harness::cli

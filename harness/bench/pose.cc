// `psl-harness bench pose --task T [--resets N] [--json]`: accuracy of Seq's `vision` position estimate
// (methods/seq/pose_source.h, App. D.2) against sim truth, per object, over N resets.
// Truth: a movable object's body origin (3-D error); a fixed object that owns a region (bin compartment, peg,
// door handle) is compared in x, y with its region centre, since its body origin is not its visible centre.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "envs/registry.h"
#include "harness/api/errors.h"
#include "harness/bench/bench.h"
#include "methods/seq/pose_source.h"

namespace harness::cli {
namespace {

struct PoseBenchArgs {
  std::string task;
  int resets = 50;
  int width = 256;
  int height = 256;
  std::vector<std::string> cameras = methods::seq::VisionViews{}.cameras;
  std::string estimator = "box";
  bool no_model_offset = false;
  bool json = false;
};

// The region an object owns, or -1.
int RegionOf(const envs::TaskInfo& task, int object) {
  for (size_t r = 0; r < task.regions.size(); ++r)
    if (task.regions[r].object_index == object) return static_cast<int>(r);
  return -1;
}

void RunPoseBench(const PoseBenchArgs& args) {
  if (!envs::HasTask(args.task)) throw UsageError(fmt::format("bench pose: unknown task '{}'", args.task));
  if (args.resets < 1) throw UsageError("bench pose: --resets must be >= 1");
  const std::unique_ptr<envs::Env> env = envs::MakeEnv(args.task);
  const envs::TaskInfo& task = env->task();
  methods::seq::VisionViews views;
  views.width = args.width;
  views.height = args.height;
  views.cameras = args.cameras;
  views.estimate.estimator = args.estimator == "box" ? vision::PositionEstimator::kBoxCenter : vision::PositionEstimator::kMean;
  views.model_center_offset = !args.no_model_offset;
  std::vector<std::vector<double>> errors(task.objects.size());
  std::vector<int> unseen(task.objects.size(), 0);
  std::vector<Eigen::Vector3d> bias(task.objects.size(), Eigen::Vector3d::Zero());  // mean signed error, movable
  double wall = 0;
  for (int i = 0; i < args.resets; ++i) {
    env->Reset(static_cast<uint64_t>(i));
    const auto t0 = std::chrono::steady_clock::now();
    const methods::seq::SceneSnapshot snap = methods::seq::VisionSnapshot(*env, views);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (size_t o = 0; o < task.objects.size(); ++o) {
      if (!snap.object_pos_w[o]) {
        ++unseen[o];
        continue;
      }
      const int region = RegionOf(task, static_cast<int>(o));
      // Truth as the Sequencer uses the estimate: body origin for what moves (its target adds site - origin),
      // the region's centre (x, y) for fixed bins and pegs.
      if (methods::seq::ObjectMoves(*env, static_cast<int>(o)) || region < 0) {
        const Eigen::Vector3d e = *snap.object_pos_w[o] - methods::seq::BodyPosition(*env, static_cast<int>(o));
        errors[o].push_back(e.norm());
        bias[o] += e / args.resets;
      }
      else
        errors[o].push_back((snap.object_pos_w[o]->head<2>() - task.regions[region].center_w.head<2>()).norm());
    }
  }
  nlohmann::json out = {{"task", task.name}, {"resets", args.resets}, {"width", args.width}, {"height", args.height},
                        {"estimator", args.estimator}, {"estimate_s_mean", wall / args.resets}, {"objects", nlohmann::json::array()}};
  for (size_t o = 0; o < task.objects.size(); ++o) {
    const bool xy = !methods::seq::ObjectMoves(*env, static_cast<int>(o)) && RegionOf(task, static_cast<int>(o)) >= 0;
    out["objects"].push_back({{"object", task.objects[o].name}, {"truth", xy ? "region_xy" : "body_origin"},
                              {"n", errors[o].size()}, {"unseen", unseen[o]}, {"median_m", Quantile(errors[o], 0.5)},
                              {"p95_m", Quantile(errors[o], 0.95)},
                              {"mean_error_xyz_m", {bias[o].x(), bias[o].y(), bias[o].z()}},
                              {"max_m", errors[o].empty() ? std::nan("") : *std::max_element(errors[o].begin(), errors[o].end())}});
  }
  if (args.json) {
    fmt::print("{}\n", out.dump(2));
    return;
  }
  fmt::print("bench pose {}: {} resets, {}x{} views ({}), {:.3f} s per estimate\n", task.name, args.resets, args.width,
             args.height, fmt::join(args.cameras, "+"), wall / args.resets);
  fmt::print("{:<16} {:<12} {:>4} {:>7} {:>9} {:>9} {:>9}  {}\n", "object", "truth", "n", "unseen", "median_m", "p95_m",
             "max_m", "mean error xyz (m)");
  for (size_t o = 0; o < task.objects.size(); ++o) {
    const auto& j = out["objects"][o];
    fmt::print("{:<16} {:<12} {:>4} {:>7} {:>9.4f} {:>9.4f} {:>9.4f}  {:+.4f} {:+.4f} {:+.4f}\n", j["object"].get<std::string>(),
               j["truth"].get<std::string>(), j["n"].get<int>(), j["unseen"].get<int>(), j["median_m"].get<double>(),
               j["p95_m"].get<double>(), j["max_m"].get<double>(), bias[o].x(), bias[o].y(), bias[o].z());
  }
}

}  // namespace

void AddBenchPoseCommand(CLI::App& bench) {
  auto args = std::make_shared<PoseBenchArgs>();
  CLI::App* cmd = bench.add_subcommand("pose", "vision position error against sim truth, per object");
  cmd->add_option("--task", args->task, "task name (psl-harness list tasks)")->required();
  cmd->add_option("--resets", args->resets, "resets (one estimate each)")->capture_default_str();
  cmd->add_option("--width", args->width, "render width of each view, px")->capture_default_str();
  cmd->add_option("--height", args->height, "render height of each view, px")->capture_default_str();
  cmd->add_option("--cameras", args->cameras, "the views (comma separated)")->delimiter(',')->capture_default_str();
  cmd->add_option("--estimator", args->estimator, "mean (paper) | box (bounding-box centre)")
      ->check(CLI::IsMember({"mean", "box"}))->capture_default_str();
  cmd->add_flag("--no-model-offset", args->no_model_offset,
                "report the raw box centre (no shape-centre-to-origin offset from the object model)");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->callback([args] { RunPoseBench(*args); });
}

}  // namespace harness::cli

#include "methods/vision/scene_estimate.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "methods/vision/mask_clean.h"
#include "methods/vision/point_index.h"

namespace vision {
namespace {

constexpr int kLabelRobot = -2;  // internal: dropped before anything leaves this file

// The segmentation of `frame`, checked.
void CheckSegmentation(const envs::Frame& frame) {
  if (static_cast<int>(frame.seg.size()) != frame.width * frame.height)
    throw std::invalid_argument(fmt::format(
        "vision::EstimateScene: camera '{}' frame has {} segmentation pixels, expected {}x{} (request seg=true)",
        frame.camera, frame.seg.size(), frame.width, frame.height));
}

// Per-pixel label of one frame: cleaned object masks win over the scene; the dilated robot mask wins over all.
std::vector<int> PixelLabels(const envs::Frame& frame, int num_objects, const VisionConfig& config) {
  const int w = frame.width, h = frame.height;
  CheckSegmentation(frame);
  std::vector<int> labels(w * h, kLabelScene);
  for (int i = 0; i < num_objects; ++i) {
    const Mask mask = CleanMask(MaskOfId(frame.seg, w, h, i));
    for (int p = 0; p < w * h; ++p)
      if (mask.pixels[p]) labels[p] = i;
  }
  const Mask robot = DilateMask(MaskOfId(frame.seg, w, h, envs::kSegRobot), config.robot_dilate_px);
  for (int p = 0; p < w * h; ++p)
    if (robot.pixels[p]) labels[p] = kLabelRobot;
  return labels;
}

// Back-projects every non-robot pixel inside the workspace, grouped by label (in pixel order per label).
void AddFramePoints(const envs::Frame& frame, int num_objects, const VisionConfig& config,
                    std::map<int, Points>* by_label) {
  const std::vector<int> labels = PixelLabels(frame, num_objects, config);
  RequireDepth(frame);
  std::vector<Points*> dst(num_objects + 1, nullptr);  // by label + 1
  for (int label = kLabelScene; label < num_objects; ++label) dst[label + 1] = &(*by_label)[label];
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u) {
      const int label = labels[v * frame.width + u];
      if (label == kLabelRobot) continue;
      if (const std::optional<Eigen::Vector3d> p = PixelPoint(frame, u, v))
        if (config.filter.workspace.contains(*p)) dst[label + 1]->push_back(*p);
    }
}

// Statistical outlier removal over the whole labelled cloud, keeping the labels of the survivors.
LabelledCloud RemoveOutliersLabelled(const LabelledCloud& in, const CloudFilterConfig& config) {
  if (static_cast<int>(in.points.size()) <= config.sor_neighbours) return in;
  LabelledCloud out;
  for (int i : StatisticalInliers(in.points, config.sor_neighbours, config.sor_std)) {
    out.points.push_back(in.points[i]);
    out.labels.push_back(in.labels[i]);
  }
  return out;
}

// Midpoint of the 2nd and 98th percentile per axis: a bounding-box centre that ignores stray points.
Eigen::Vector3d BoxCenter(const Points& points) {
  Eigen::Vector3d center;
  std::vector<double> v(points.size());
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < points.size(); ++i) v[i] = points[i][k];
    std::sort(v.begin(), v.end());
    const size_t lo = static_cast<size_t>(0.02 * (v.size() - 1)), hi = static_cast<size_t>(0.98 * (v.size() - 1) + 0.5);
    center[k] = 0.5 * (v[lo] + v[hi]);
  }
  return center;
}

}  // namespace

namespace {

// The dilated robot mask of each frame (checked), which every object's mask loses.
std::vector<Mask> RobotMasks(const std::vector<envs::Frame>& frames, const VisionConfig& config) {
  std::vector<Mask> robots;
  for (const envs::Frame& frame : frames) {
    CheckSegmentation(frame);
    robots.push_back(DilateMask(MaskOfId(frame.seg, frame.width, frame.height, envs::kSegRobot), config.robot_dilate_px));
  }
  return robots;
}

// One object's filtered points from its own masks: cleaned mask minus the robot, back-projected, cropped,
// voxelized, outliers removed among its own points.
Points OwnPoints(const std::vector<envs::Frame>& frames, const std::vector<Mask>& robots, int object,
                 const VisionConfig& config) {
  Points points;
  for (size_t f = 0; f < frames.size(); ++f) {
    const envs::Frame& frame = frames[f];
    Mask mask = CleanMask(MaskOfId(frame.seg, frame.width, frame.height, object));
    if (mask.Count() == 0) continue;
    for (size_t p = 0; p < mask.pixels.size(); ++p) mask.pixels[p] = mask.pixels[p] && !robots[f].pixels[p];
    const Points seen = CropToBox(BackProject(frame, &mask), config.filter.workspace);
    points.insert(points.end(), seen.begin(), seen.end());
  }
  points = VoxelDownsample(points, config.filter.voxel_m);
  if (static_cast<int>(points.size()) > config.filter.sor_neighbours)
    points = RemoveStatisticalOutliers(points, config.filter.sor_neighbours, config.filter.sor_std);
  return points;
}

std::optional<Eigen::Vector3d> PositionOf(const Points& points, const VisionConfig& config) {
  if (static_cast<int>(points.size()) < config.min_object_points) return std::nullopt;
  return config.estimator == PositionEstimator::kMean ? Centroid(points) : BoxCenter(points);
}

}  // namespace

std::optional<Eigen::Vector3d> EstimateObject(const std::vector<envs::Frame>& frames, int object,
                                              const VisionConfig& config) {
  return PositionOf(OwnPoints(frames, RobotMasks(frames, config), object, config), config);
}

SceneEstimate EstimateObjects(const std::vector<envs::Frame>& frames, int num_objects, const std::vector<int>& objects,
                              const VisionConfig& config) {
  const std::vector<Mask> robots = RobotMasks(frames, config);
  SceneEstimate estimate;
  estimate.object_pos_w.assign(num_objects, std::nullopt);
  estimate.object_num_points.assign(num_objects, 0);
  for (const int i : objects) {
    if (i < 0 || i >= num_objects)
      throw std::invalid_argument(fmt::format("vision::EstimateObjects: object {} outside 0..{}", i, num_objects - 1));
    const Points points = OwnPoints(frames, robots, i, config);
    estimate.object_num_points[i] = static_cast<int>(points.size());
    estimate.object_pos_w[i] = PositionOf(points, config);
    for (const Eigen::Vector3d& p : points) {
      estimate.scene.points.push_back(p);
      estimate.scene.labels.push_back(i);
    }
  }
  return estimate;
}

Points LabelledCloud::PointsWithLabel(int label) const {
  Points out;
  for (size_t i = 0; i < points.size(); ++i)
    if (labels[i] == label) out.push_back(points[i]);
  return out;
}

Points LabelledCloud::PointsWithoutLabel(int label) const {
  Points out;
  for (size_t i = 0; i < points.size(); ++i)
    if (labels[i] != label) out.push_back(points[i]);
  return out;
}

SceneEstimate EstimateScene(const std::vector<envs::Frame>& frames, int num_objects, const VisionConfig& config) {
  // Projection and segmentation, per view; the views are merged per label.
  std::map<int, Points> by_label;
  for (const envs::Frame& frame : frames) AddFramePoints(frame, num_objects, config, &by_label);
  // Voxel grid per label, so that a voxel never mixes an object with its support.
  LabelledCloud merged;
  for (const auto& [label, points] : by_label) {
    for (const Eigen::Vector3d& p : VoxelDownsample(points, config.filter.voxel_m)) {
      merged.points.push_back(p);
      merged.labels.push_back(label);
    }
  }
  // Outlier removal on the robot-free scene, then one mean per object.
  SceneEstimate estimate;
  estimate.scene = RemoveOutliersLabelled(merged, config.filter);
  estimate.object_pos_w.assign(num_objects, std::nullopt);
  estimate.object_num_points.assign(num_objects, 0);
  for (int i = 0; i < num_objects; ++i) {
    const Points object = estimate.scene.PointsWithLabel(i);
    estimate.object_num_points[i] = static_cast<int>(object.size());
    if (static_cast<int>(object.size()) < config.min_object_points) continue;
    estimate.object_pos_w[i] = config.estimator == PositionEstimator::kMean ? Centroid(object) : BoxCenter(object);
  }
  return estimate;
}

}  // namespace vision

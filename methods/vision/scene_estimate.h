// The vision pose estimate of PSL's Sequencing Module (paper App. D.2): calibrated RGB-D views + segmentation
// -> labelled world point cloud -> crop / voxel / outlier removal -> robot removed -> object position = mean of
// its points. The segmentation comes from the renderer (envs::Frame::seg) and stands in for SAM; everything
// after the mask is what a learned segmenter would feed.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "envs/env.h"
#include "methods/vision/cloud_filter.h"

namespace vision {

constexpr int kLabelScene = -1;  // a scene point that belongs to no task object (table, bins, walls, pegs)

// How an object's points become one position.
enum class PositionEstimator {
  kMean,       // the paper's: mean of the object's points (biased toward the cameras by the visible surface)
  kBoxCenter,  // centre of the points' axis-aligned bounding box (2nd-98th percentile per axis): unbiased for
               // objects whose extremes are visible from the views (silhouettes), unlike the mean
};

// Settings of the estimate.
struct VisionConfig {
  PositionEstimator estimator = PositionEstimator::kMean;
  CloudFilterConfig filter;     // crop box, voxel size, outlier removal
  int robot_dilate_px = 2;      // robot mask grown by this many pixels before removal (mixed edge pixels)
  int min_object_points = 5;    // fewer filtered points than this: the object counts as not seen
};

// A point cloud whose points carry a label: a TaskInfo object index or kLabelScene. Robot points never appear.
struct LabelledCloud {
  Points points;            // world frame, m
  std::vector<int> labels;  // same size as points
  // The points with this label.
  Points PointsWithLabel(int label) const;
  // The points with any label other than `label`.
  Points PointsWithoutLabel(int label) const;
};

// What the estimate produced for one set of views.
struct SceneEstimate {
  std::vector<std::optional<Eigen::Vector3d>> object_pos_w;  // per TaskInfo object: mean of its points, world, m;
                                                             // nullopt when it was not seen (occluded, away)
  std::vector<int> object_num_points;                        // per object: filtered points behind the mean
  LabelledCloud scene;                                       // robot-free filtered cloud, objects labelled
};

// Runs the pipeline on frames that carry depth and segmentation (and K, T_world_cam). `num_objects` is the
// size of TaskInfo::objects. Throws std::invalid_argument when a frame lacks depth or segmentation.
SceneEstimate EstimateScene(const std::vector<envs::Frame>& frames, int num_objects, const VisionConfig& config);

// One object's position alone (the Sequencer's per-step stage checks): its cleaned mask minus the dilated robot
// mask, back-projected, cropped, voxelized and cleaned of outliers among its own points, then `config.estimator`.
// Cheaper than EstimateScene (no other masks, no scene cloud). It differs from EstimateScene's estimate of the
// same object where other objects' masks or the scene's points change the outlier test; against the sim it is as
// accurate (tests/seq/vision_render_test.cc). nullopt when fewer than min_object_points remain. Throws
// std::invalid_argument as EstimateScene.
std::optional<Eigen::Vector3d> EstimateObject(const std::vector<envs::Frame>& frames, int object,
                                              const VisionConfig& config);

// EstimateObject for each of `objects` (TaskInfo indices < num_objects) in one pass (the robot masks once per
// frame): positions per object (nullopt for the others and the unseen) and a cloud of only those objects' points,
// labelled; no scene points. The Sequencer's later stage moves, where the table, bins and pegs are as it saw them
// at reset and only what moves needs a new look. Throws std::invalid_argument as EstimateScene, and for an index
// outside the task's objects.
SceneEstimate EstimateObjects(const std::vector<envs::Frame>& frames, int num_objects, const std::vector<int>& objects,
                              const VisionConfig& config);

}  // namespace vision

// Depth back-projection (paper App. D.2, "Projection"): pixels of a calibrated depth image to world points.
// Pure geometry over envs::Frame; no renderer, no MuJoCo.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "envs/env.h"
#include "methods/vision/mask_clean.h"

namespace vision {

// A point set, world frame, m. Kept as plain Eigen so headers stay free of PCL.
using Points = std::vector<Eigen::Vector3d>;

// Pixel convention (as envs/core/renderer.cc builds K, with cx = (width - 1) / 2): K maps a camera-frame point to
// the image coordinates of pixel centres, so pixel (u, v) (column u, row v) is at (u, v). Depth is z along the
// optical axis (envs::Frame::depth_m).
// Returns the world point of every pixel with finite depth in (0, max_depth_m) and, when `mask` is given, a
// nonzero mask value. Throws std::invalid_argument when the frame has no depth or sizes disagree.
Points BackProject(const envs::Frame& frame, const Mask* mask = nullptr, double max_depth_m = 10.0);

// Throws std::invalid_argument when the frame has no depth or its size disagrees with width x height.
void RequireDepth(const envs::Frame& frame);
// The world point of pixel (u, v) when its depth is finite and in (0, max_depth_m); the frame's depth must be
// there (RequireDepth).
std::optional<Eigen::Vector3d> PixelPoint(const envs::Frame& frame, int u, int v, double max_depth_m = 10.0);

// The camera-frame point of one pixel centre at depth z (the inverse of K).
Eigen::Vector3d PixelToCamera(const Eigen::Matrix3d& K, double u, double v, double z);

// Mean of a non-empty point set. Throws std::invalid_argument on an empty set.
Eigen::Vector3d Centroid(const Points& points);

}  // namespace vision

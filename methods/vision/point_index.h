// A k-d tree over a fixed point set for one-query-at-a-time searches: FLANN's single k-d tree built as
// pcl::KdTreeFLANN builds it (leaf size 15, exact search), so results are the same, but queried through the tree
// directly. PCL's KdTreeFLANN sends every single query through FLANN's batch search, which opens an OpenMP
// parallel region per call; that overhead was about a third of the Sequencing Module's estimate and planning
// time (methods/seq/README.md, "Cost"). Not thread-safe (one scratch result buffer); header free of PCL/FLANN.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "methods/vision/depth_cloud.h"

namespace vision {

class PointIndex {
 public:
  // Indexes `points` (world, m; copied as float). An empty set is allowed: every query then finds nothing.
  explicit PointIndex(const Points& points);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  size_t size() const { return xyz_.size() / 3; }
  // Point i as stored (float precision), m.
  Eigen::Vector3d point(size_t i) const { return {xyz_[3 * i], xyz_[3 * i + 1], xyz_[3 * i + 2]}; }
  // True when some point lies strictly within `radius` of p (squared distances compared in float, as PCL).
  bool AnyWithin(const Eigen::Vector3d& p, double radius) const;
  // The indices of every point strictly within `radius` of p, in no particular order, into *out (cleared).
  void Within(const Eigen::Vector3d& p, double radius, std::vector<size_t>* out) const;

 private:
  struct Tree;
  std::vector<float> xyz_;  // size() x 3, row-major
  std::unique_ptr<Tree> tree_;
};

// The indices of the points that pcl::StatisticalOutlierRemoval keeps (mean distance to the k nearest neighbours
// at most mean + std_mul * stddev over the cloud; PCL's arithmetic), ascending. Sets of at most k points are kept
// whole.
std::vector<int> StatisticalInliers(const Points& points, int k, double std_mul);

}  // namespace vision

// Point-cloud cleanup with PCL (paper App. D.2 "Projection"): workspace crop, voxel down-sampling, statistical
// outlier removal. The PCL types stay inside the .cc; callers pass and get vision::Points.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "methods/vision/depth_cloud.h"

namespace vision {

// Settings of the cleanup, paper values by default.
struct CloudFilterConfig {
  Eigen::AlignedBox3d workspace{Eigen::Vector3d(-0.6, -0.8, 0.6), Eigen::Vector3d(0.8, 0.8, 1.8)};  // crop box, world, m
  double voxel_m = 0.005;   // voxel edge, m (paper: 0.005)
  int sor_neighbours = 20;  // k of the statistical outlier removal (paper: 20)
  double sor_std = 2.0;     // a point is an outlier when its mean k-NN distance exceeds mean + sor_std * stddev
                            // (official code: open3d std_ratio = 2.0)
};

// Points inside the box (inclusive).
Points CropToBox(const Points& points, const Eigen::AlignedBox3d& box);
// One point per occupied voxel: the centroid of the points in it (pcl::VoxelGrid).
Points VoxelDownsample(const Points& points, double voxel_m);
// Drops points whose mean distance to their k nearest neighbours is more than `std_mul` standard deviations
// above the cloud's mean (pcl::StatisticalOutlierRemoval). Clouds with at most k points are returned as is.
Points RemoveStatisticalOutliers(const Points& points, int k, double std_mul);
// Crop, then voxel, then outlier removal, as configured.
Points FilterCloud(const Points& points, const CloudFilterConfig& config);

// Height of the support the scene stands on (table top, bin floors): the lowest z slab `slab_m` thick that holds
// at least `min_fraction` of the points (a large horizontal surface), as the median z of its points. nullopt when
// no slab qualifies or there are fewer than `min_points` points.
std::optional<double> EstimateSupportHeight(const Points& points, double slab_m = 0.005, double min_fraction = 0.1,
                                            int min_points = 100);
// The points plus, under each point higher than floor_z + step_m, a column of points every step_m down to floor_z:
// what a camera sees of a surface hides what is under it, and on a support that is the rest of the object (the
// inner faces of bin walls, the far side of a can). Call VoxelDownsample afterwards to merge the columns.
Points FillBelow(const Points& points, double floor_z, double step_m);

}  // namespace vision

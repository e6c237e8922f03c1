#include "methods/vision/cloud_filter.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <stdexcept>

#include <fmt/format.h>

namespace vision {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const Points& points) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const Eigen::Vector3d& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return cloud;
}

Points FromPcl(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  Points points;
  points.reserve(cloud.size());
  for (const pcl::PointXYZ& p : cloud) points.emplace_back(p.x, p.y, p.z);
  return points;
}

}  // namespace

Points CropToBox(const Points& points, const Eigen::AlignedBox3d& box) {
  Points inside;
  for (const Eigen::Vector3d& p : points)
    if (box.contains(p)) inside.push_back(p);
  return inside;
}

Points VoxelDownsample(const Points& points, double voxel_m) {
  if (!(voxel_m > 0)) throw std::invalid_argument(fmt::format("vision::VoxelDownsample: voxel size {} must be > 0", voxel_m));
  if (points.empty()) return {};
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(ToPcl(points));
  const float leaf = static_cast<float>(voxel_m);
  grid.setLeafSize(leaf, leaf, leaf);
  pcl::PointCloud<pcl::PointXYZ> out;
  grid.filter(out);
  return FromPcl(out);
}

Points RemoveStatisticalOutliers(const Points& points, int k, double std_mul) {
  if (k < 1) throw std::invalid_argument(fmt::format("vision::RemoveStatisticalOutliers: k = {} must be >= 1", k));
  if (static_cast<int>(points.size()) <= k) return points;
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  sor.setInputCloud(ToPcl(points));
  sor.setMeanK(k);
  sor.setStddevMulThresh(std_mul);
  pcl::PointCloud<pcl::PointXYZ> out;
  sor.filter(out);
  return FromPcl(out);
}

Points FilterCloud(const Points& points, const CloudFilterConfig& config) {
  return RemoveStatisticalOutliers(VoxelDownsample(CropToBox(points, config.workspace), config.voxel_m),
                                   config.sor_neighbours, config.sor_std);
}

}  // namespace vision

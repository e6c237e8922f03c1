#include "methods/vision/cloud_filter.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <stdexcept>
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "methods/vision/point_index.h"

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
  Points out;
  for (int i : StatisticalInliers(points, k, std_mul)) out.push_back(points[i]);
  return out;
}

Points FilterCloud(const Points& points, const CloudFilterConfig& config) {
  return RemoveStatisticalOutliers(VoxelDownsample(CropToBox(points, config.workspace), config.voxel_m),
                                   config.sor_neighbours, config.sor_std);
}

std::optional<double> EstimateSupportHeight(const Points& points, double slab_m, double min_fraction, int min_points) {
  if (static_cast<int>(points.size()) < min_points || !(slab_m > 0)) return std::nullopt;
  std::vector<double> z;
  z.reserve(points.size());
  for (const Eigen::Vector3d& p : points) z.push_back(p.z());
  std::sort(z.begin(), z.end());
  // Slide a slab up from the lowest point; the first that holds enough points is the support.
  const size_t need = std::max<size_t>(1, static_cast<size_t>(std::ceil(min_fraction * z.size())));
  for (size_t lo = 0, hi = 0; lo < z.size(); ++lo) {
    while (hi < z.size() && z[hi] < z[lo] + slab_m) ++hi;
    if (hi - lo >= need) return z[lo + (hi - lo) / 2];
  }
  return std::nullopt;
}

Points FillBelow(const Points& points, double floor_z, double step_m) {
  if (!(step_m > 0)) throw std::invalid_argument(fmt::format("vision::FillBelow: step {} must be > 0", step_m));
  Points out = points;
  for (const Eigen::Vector3d& p : points)
    for (double z = p.z() - step_m; z > floor_z + 1e-9; z -= step_m) out.emplace_back(p.x(), p.y(), z);
  return out;
}

}  // namespace vision

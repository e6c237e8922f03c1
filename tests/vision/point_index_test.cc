// vision::PointIndex and StatisticalInliers against PCL's own KdTreeFLANN and StatisticalOutlierRemoval, which
// they replace: the same answers on random clouds with noise and duplicates.
#include "methods/vision/point_index.h"

#include <gtest/gtest.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <random>

namespace {

// A noisy 5 mm grid surface with far outliers and a few exact duplicates.
vision::Points NoisyCloud(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.001);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  vision::Points points;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) points.emplace_back(0.005 * i + noise(rng), 0.005 * j + noise(rng), 0.8 + noise(rng));
  for (int i = 0; i < 30; ++i) points.emplace_back(u(rng), u(rng), 1.0 + u(rng));
  for (int i = 0; i < 10; ++i) points.push_back(points[37 * i]);
  return points;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const vision::Points& points) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const Eigen::Vector3d& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return cloud;
}

TEST(PointIndex, RadiusQueriesMatchPclKdTree) {
  const vision::Points points = NoisyCloud(1);
  const vision::PointIndex index(points);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(ToPcl(points));
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-0.05, 0.25);
  std::vector<size_t> ours;
  for (int q = 0; q < 500; ++q) {
    const Eigen::Vector3d p(u(rng), u(rng), 0.8 + 0.2 * (u(rng) - 0.1));
    const double r = 0.002 + 0.0001 * q;
    pcl::Indices theirs;
    std::vector<float> d2;
    tree.radiusSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), r, theirs, d2);
    index.Within(p, r, &ours);
    std::vector<size_t> sorted_theirs(theirs.begin(), theirs.end());
    std::sort(sorted_theirs.begin(), sorted_theirs.end());
    std::sort(ours.begin(), ours.end());
    ASSERT_EQ(ours, sorted_theirs) << "query " << q;
    EXPECT_EQ(index.AnyWithin(p, r), !theirs.empty()) << "query " << q;
  }
}

TEST(PointIndex, EmptySetFindsNothing) {
  const vision::PointIndex index(vision::Points{});
  std::vector<size_t> hits{1, 2};
  index.Within(Eigen::Vector3d::Zero(), 1.0, &hits);
  EXPECT_TRUE(hits.empty());
  EXPECT_FALSE(index.AnyWithin(Eigen::Vector3d::Zero(), 1.0));
}

TEST(StatisticalInliers, KeepsExactlyWhatPclKeeps) {
  for (uint64_t seed : {3, 4, 5}) {
    const vision::Points points = NoisyCloud(seed);
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(ToPcl(points));
    sor.setMeanK(20);
    sor.setStddevMulThresh(2.0);
    pcl::Indices kept;
    sor.filter(kept);
    const std::vector<int> ours = vision::StatisticalInliers(points, 20, 2.0);
    ASSERT_EQ(ours.size(), kept.size()) << "seed " << seed;
    EXPECT_TRUE(std::equal(ours.begin(), ours.end(), kept.begin())) << "seed " << seed;
    EXPECT_LT(ours.size(), points.size());  // the far points go
  }
}

TEST(StatisticalInliers, SmallSetsAreKeptWhole) {
  const vision::Points three = {{0, 0, 0}, {1, 0, 0}, {5, 5, 5}};
  EXPECT_EQ(vision::StatisticalInliers(three, 20, 2.0), (std::vector<int>{0, 1, 2}));
  EXPECT_THROW(vision::StatisticalInliers(three, 0, 2.0), std::invalid_argument);
}

}  // namespace

#include "methods/vision/cloud_filter.h"

#include <gtest/gtest.h>
#include <random>

namespace {

// A dense 10 cm x 10 cm square at z = 0.8 sampled every 1 mm.
vision::Points DenseSquare() {
  vision::Points points;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) points.emplace_back(0.001 * i, 0.001 * j, 0.8);
  return points;
}

TEST(CloudFilter, VoxelGridLeavesAtMostOnePointPerVoxel) {
  const vision::Points out = vision::VoxelDownsample(DenseSquare(), 0.005);
  // 100 mm / 5 mm = 20 voxels per side (PCL's grid may shift by one cell at the border).
  EXPECT_GE(out.size(), 400u);
  EXPECT_LE(out.size(), 21u * 21u);
  for (size_t a = 0; a < out.size(); ++a)
    for (size_t b = a + 1; b < out.size(); ++b) ASSERT_GT((out[a] - out[b]).norm(), 0.002);
}

TEST(CloudFilter, VoxelGridRejectsNonPositiveSize) {
  EXPECT_THROW(vision::VoxelDownsample(DenseSquare(), 0.0), std::invalid_argument);
}

TEST(CloudFilter, OutlierRemovalDropsIsolatedPointsAndKeepsTheSurface) {
  vision::Points points = vision::VoxelDownsample(DenseSquare(), 0.005);
  const size_t surface = points.size();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 10; ++i) points.emplace_back(u(rng), u(rng), 1.2 + u(rng));  // far-away outliers
  const vision::Points out = vision::RemoveStatisticalOutliers(points, 20, 2.0);
  for (const Eigen::Vector3d& p : out) EXPECT_NEAR(p.z(), 0.8, 1e-6);
  EXPECT_GE(out.size(), surface * 95 / 100);  // borders of the square may lose a few
}

TEST(CloudFilter, CropKeepsOnlyPointsInsideTheBox) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(0, 0, 0.7), Eigen::Vector3d(0.0495, 0.0995, 0.9));
  const vision::Points out = vision::CropToBox(DenseSquare(), box);
  EXPECT_EQ(out.size(), 50u * 100u);
}

}  // namespace

namespace {

TEST(CloudFilter, SupportHeightIsTheLowestLargeHorizontalSurface) {
  // A floor square at z = 0.8, a wall rising from it to 0.9 and a few stray points below the floor.
  vision::Points points = vision::VoxelDownsample(DenseSquare(), 0.005);
  for (int i = 0; i < 20; ++i)
    for (int k = 0; k < 20; ++k) points.emplace_back(0.005 * i, 0.1, 0.8 + 0.005 * k);
  for (int i = 0; i < 5; ++i) points.emplace_back(0.01 * i, 0.05, 0.70 + 0.01 * i);
  const std::optional<double> z = vision::EstimateSupportHeight(points);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(*z, 0.8, 0.003);
  // Too few points, or nothing flat and large enough: no support.
  EXPECT_FALSE(vision::EstimateSupportHeight(vision::Points(points.begin(), points.begin() + 50)).has_value());
  vision::Points column;
  for (int k = 0; k < 400; ++k) column.emplace_back(0, 0, 0.8 + 0.005 * k);
  EXPECT_FALSE(vision::EstimateSupportHeight(column).has_value());
}

TEST(CloudFilter, FillBelowAddsColumnsDownToTheFloor) {
  const vision::Points top = {{0.1, 0.2, 0.9}, {0.3, 0.2, 0.81}};
  const vision::Points filled = vision::FillBelow(top, 0.8, 0.005);
  // 0.9 -> 19 points strictly between the floor and the top; 0.81 -> 1 (0.805).
  EXPECT_EQ(filled.size(), 2u + 19u + 1u);
  for (const Eigen::Vector3d& p : filled) EXPECT_GT(p.z(), 0.8);
  int under_first = 0;
  for (const Eigen::Vector3d& p : filled) under_first += p.head<2>().isApprox(Eigen::Vector2d(0.1, 0.2)) && p.z() < 0.9;
  EXPECT_EQ(under_first, 19);
  EXPECT_THROW(vision::FillBelow(top, 0.8, 0.0), std::invalid_argument);
}

}  // namespace

#include "methods/vision/depth_cloud.h"

#include <gtest/gtest.h>

#include "tests/vision/synthetic_frame.h"

namespace {

using vision_test::LookAt;
using vision_test::RenderSynthetic;
using vision_test::SyntheticScene;

// Distance of a world point to the synthetic scene's surfaces (table plane or sphere), m.
double DistanceToScene(const SyntheticScene& s, const Eigen::Vector3d& p) {
  const double sphere = std::abs((p - s.sphere_center).norm() - s.sphere_radius);
  const double table = std::abs(p.z() - s.table_z);
  return std::min(sphere, table);
}

TEST(DepthCloud, BackProjectedPointsLieOnTheSurfacesWithin2mm) {
  SyntheticScene scene;
  const envs::Frame f = RenderSynthetic(scene, LookAt({0.6, 0.3, 1.4}, {0, 0, 0.8}), 96, 72);
  const vision::Points points = vision::BackProject(f);
  ASSERT_GT(points.size(), 5000u);
  double worst = 0;
  for (const Eigen::Vector3d& p : points) worst = std::max(worst, DistanceToScene(scene, p));
  EXPECT_LT(worst, 0.002);
}

TEST(DepthCloud, MaskSelectsOnlyTheObjectPixels) {
  SyntheticScene scene;
  const envs::Frame f = RenderSynthetic(scene, LookAt({0.0, 0.0, 1.5}, {0.0, 0.0, 0.8}), 80, 80);
  const vision::Mask mask = vision::MaskOfId(f.seg, f.width, f.height, 0);
  const vision::Points points = vision::BackProject(f, &mask);
  ASSERT_EQ(static_cast<int>(points.size()), mask.Count());
  for (const Eigen::Vector3d& p : points)
    EXPECT_NEAR((p - scene.sphere_center).norm(), scene.sphere_radius, 0.002);
}

TEST(DepthCloud, PixelToCameraInvertsTheIntrinsics) {
  Eigen::Matrix3d K;
  K << 500, 0, 320, 0, 480, 240, 0, 0, 1;
  const Eigen::Vector3d p(0.1, -0.2, 1.3);
  const Eigen::Vector3d uv = K * p / p.z();
  EXPECT_TRUE(vision::PixelToCamera(K, uv.x(), uv.y(), p.z()).isApprox(p, 1e-12));
}

TEST(DepthCloud, FrameWithoutDepthIsAnErrorNamingTheCamera) {
  envs::Frame f;
  f.camera = "agentview";
  f.width = 4;
  f.height = 4;
  EXPECT_THROW(
      {
        try {
          vision::BackProject(f);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("agentview"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

TEST(DepthCloud, CentroidOfEmptySetThrows) { EXPECT_THROW(vision::Centroid({}), std::invalid_argument); }

}  // namespace

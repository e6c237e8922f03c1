#include "methods/vision/scene_estimate.h"

#include <gtest/gtest.h>

#include "tests/vision/synthetic_frame.h"

namespace {

using vision_test::LookAt;
using vision_test::RenderSynthetic;
using vision_test::SyntheticScene;

TEST(SceneEstimate, TwoViewsPutTheSphereMeanNearItsCentreAndDropTheRobot) {
  SyntheticScene scene;
  const std::vector<envs::Frame> frames = {
      RenderSynthetic(scene, LookAt({0.7, 0.0, 1.3}, scene.sphere_center), 160, 120),
      RenderSynthetic(scene, LookAt({-0.3, 0.6, 1.3}, scene.sphere_center), 160, 120)};
  const vision::SceneEstimate est = vision::EstimateScene(frames, 1, vision::VisionConfig{});
  ASSERT_TRUE(est.object_pos_w[0].has_value());
  // The mean of the visible surface sits between the centre and the cameras: within a radius, biased upward.
  const Eigen::Vector3d err = *est.object_pos_w[0] - scene.sphere_center;
  EXPECT_LT(err.norm(), scene.sphere_radius);
  EXPECT_GT(err.z(), 0);
  // No robot point survives, and every surviving object point lies on the sphere.
  for (size_t i = 0; i < est.scene.points.size(); ++i) {
    const Eigen::Vector3d& p = est.scene.points[i];
    EXPECT_FALSE(p.x() > scene.robot_box_x[0] + 0.01 && p.x() < scene.robot_box_x[1] - 0.01 && p.z() < 0.81);
    if (est.scene.labels[i] == 0) {
      EXPECT_NEAR((p - scene.sphere_center).norm(), scene.sphere_radius, 0.004);
    }
  }
}

TEST(SceneEstimate, UnseenObjectHasNoEstimate) {
  SyntheticScene scene;
  const envs::Frame f = RenderSynthetic(scene, LookAt({0.7, 0.0, 1.3}, scene.sphere_center), 64, 48);
  const vision::SceneEstimate est = vision::EstimateScene({f}, 2, vision::VisionConfig{});
  EXPECT_TRUE(est.object_pos_w[0].has_value());
  EXPECT_FALSE(est.object_pos_w[1].has_value());
  EXPECT_EQ(est.object_num_points[1], 0);
}

TEST(SceneEstimate, FrameWithoutSegmentationIsRejected) {
  SyntheticScene scene;
  envs::Frame f = RenderSynthetic(scene, LookAt({0.7, 0.0, 1.3}, scene.sphere_center), 32, 24);
  f.seg.clear();
  EXPECT_THROW(vision::EstimateScene({f}, 1, vision::VisionConfig{}), std::invalid_argument);
}

}  // namespace

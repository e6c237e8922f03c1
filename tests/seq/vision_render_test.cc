// The vision estimate's frames (depth + segmentation, no RGB) come from the segmentation pass alone
// (envs/core/renderer.cc): its depth must be the colour pass's, pixel for pixel, on every view Seq renders.
#include <gtest/gtest.h>

#include <algorithm>

#include "envs/registry.h"
#include "methods/seq/pose_source.h"

namespace {

TEST(VisionRender, DepthFromTheSegmentationPassEqualsTheColourPass) {
  for (const char* task : {"RS-Lift", "RS-CanBread", "RS-NutAssembly", "RS-Door"}) {
    const auto env = envs::MakeEnv(task);
    env->Reset(3);
    for (const std::string& camera : methods::seq::VisionViews{}.cameras) {
      for (int size : {128, 256}) {
        const envs::Frame seg_only = env->Render({camera, size, size, /*rgb=*/false, /*depth=*/true, /*seg=*/true});
        const envs::Frame colour = env->Render({camera, size, size, /*rgb=*/true, /*depth=*/true, /*seg=*/true});
        ASSERT_EQ(seg_only.depth_m.size(), colour.depth_m.size());
        size_t differ = 0;
        for (size_t p = 0; p < colour.depth_m.size(); ++p) differ += seg_only.depth_m[p] != colour.depth_m[p];
        EXPECT_EQ(differ, 0u) << task << " " << camera << " " << size;
        EXPECT_EQ(seg_only.seg, colour.seg) << task << " " << camera << " " << size;
      }
    }
  }
}
}  // namespace

namespace {

// The per-step stage checks estimate one object alone (vision::EstimateObject, the Sequencer's condition views at
// 128 px). Against the sim it is as good as the whole-scene estimate on the same frames: within 1 cm, or within
// 2 mm of the scene estimate's own error (at 128 px the scene's outlier test trims small objects next to their
// neighbours: up to 1.6 cm off on RS-CanBread where the one-object estimate is 2-5 mm off), and it sees what the
// scene estimate sees.
TEST(VisionRender, OneObjectEstimateAgreesWithTheSceneEstimate) {
  for (const char* task : {"RS-Can", "RS-CanBread", "RS-CerealMilk", "RS-NutAssembly"}) {
    const auto env = envs::MakeEnv(task);
    methods::seq::VisionViews views;
    views.width = views.height = 128;
    for (uint64_t seed = 0; seed < 4; ++seed) {
      env->Reset(seed);
      const std::vector<envs::Frame> frames = methods::seq::RenderViews(*env, views);
      const methods::seq::SceneSnapshot scene = methods::seq::SnapshotFromFrames(*env, frames, views);
      for (int i = 0; i < static_cast<int>(env->task().objects.size()); ++i) {
        if (!methods::seq::ObjectMoves(*env, i)) continue;
        const std::optional<Eigen::Vector3d> one = methods::seq::ObjectFromFrames(*env, frames, views, i);
        if (scene.object_pos_w[i]) {
          ASSERT_TRUE(one.has_value()) << task << " seed " << seed << " object " << i;
        }
        if (!one) continue;
        const Eigen::Vector3d truth = methods::seq::BodyPosition(*env, i);
        const double scene_error = scene.object_pos_w[i] ? (*scene.object_pos_w[i] - truth).norm() : 0.015;
        EXPECT_LE((*one - truth).norm(), std::max(0.01, scene_error + 0.002)) << task << " seed " << seed << " object " << i;
      }
    }
  }
}

// The later stage moves' estimate (MovingObjectsFromFrames): every moving object as ObjectFromFrames gives it, no
// fixed object and no scene point, and every point near its own object (within 15 cm of its body origin: a nut's
// handle reaches ~10 cm from its ring's centre).
TEST(VisionRender, MovingObjectsEstimateIsTheOneObjectEstimateOfEachMovingObject) {
  for (const char* task : {"RS-CanBread", "RS-NutAssembly", "RS-CerealMilk"}) {
    const auto env = envs::MakeEnv(task);
    const methods::seq::VisionViews views;
    env->Reset(3);
    const std::vector<envs::Frame> frames = methods::seq::RenderViews(*env, views);
    const methods::seq::SceneSnapshot moving = methods::seq::MovingObjectsFromFrames(*env, frames, views);
    const int n = static_cast<int>(env->task().objects.size());
    ASSERT_EQ(static_cast<int>(moving.object_pos_w.size()), n) << task;
    int moving_seen = 0;
    for (int i = 0; i < n; ++i) {
      if (!methods::seq::ObjectMoves(*env, i)) {
        EXPECT_FALSE(moving.object_pos_w[i].has_value()) << task << " fixed object " << i;
        continue;
      }
      const std::optional<Eigen::Vector3d> one = methods::seq::ObjectFromFrames(*env, frames, views, i);
      ASSERT_EQ(one.has_value(), moving.object_pos_w[i].has_value()) << task << " object " << i;
      if (!one) continue;
      ++moving_seen;
      EXPECT_LT((*one - *moving.object_pos_w[i]).norm(), 1e-12) << task << " object " << i;
    }
    EXPECT_GT(moving_seen, 0) << task;
    ASSERT_EQ(moving.cloud.points.size(), moving.cloud.labels.size());
    ASSERT_FALSE(moving.cloud.points.empty()) << task;
    for (size_t k = 0; k < moving.cloud.points.size(); ++k) {
      const int label = moving.cloud.labels[k];
      ASSERT_GE(label, 0) << task << ": a scene point in the moving objects' cloud";
      ASSERT_TRUE(methods::seq::ObjectMoves(*env, label)) << task << ": fixed object " << label;
      EXPECT_LT((moving.cloud.points[k] - methods::seq::BodyPosition(*env, label)).norm(), 0.15) << task << " label " << label;
    }
  }
}

}  // namespace

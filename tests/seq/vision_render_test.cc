// The vision estimate's frames (depth + segmentation, no RGB) come from the segmentation pass alone
// (envs/core/renderer.cc): its depth must be the colour pass's, pixel for pixel, on every view Seq renders.
#include <gtest/gtest.h>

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

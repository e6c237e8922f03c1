// Rendering: golden images per fixed camera (deterministic), depth back-projection accuracy, segmentation
// ids, intrinsics/extrinsics conventions. Regenerate the goldens with PSL_REGENERATE_GOLDEN=1 (then look at
// tests/envs_core/golden/*.png and commit them).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "envs/core/mujoco_env.h"
#include "envs/core/renderer.h"
#include "envs/core/table_cube_task.h"

namespace envs {
namespace {

const std::filesystem::path kGoldenDir = std::filesystem::path(PSL_SOURCE_DIR) / "tests/envs_core/golden";

cv::Mat ToBgr(const Frame& f) {
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// The ray through pixel (u, v) in world coordinates: origin and unit direction.
std::pair<Eigen::Vector3d, Eigen::Vector3d> PixelRay(const Frame& f, int u, int v) {
  const Eigen::Vector3d dir_cam = f.K.inverse() * Eigen::Vector3d(u, v, 1.0);
  return {f.T_world_cam.translation(), (f.T_world_cam.linear() * dir_cam).normalized()};
}

Eigen::Vector3d BackProject(const Frame& f, int u, int v) {
  const double z = f.depth_m[v * f.width + u];
  return f.T_world_cam * (z * (f.K.inverse() * Eigen::Vector3d(u, v, 1.0)));
}

Eigen::Vector2d Project(const Frame& f, const Eigen::Vector3d& p_w) {
  const Eigen::Vector3d p = f.K * (f.T_world_cam.inverse() * p_w);
  return p.head<2>() / p.z();
}

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    env_ = MakeMujocoEnv(MakeTableCubeTask());
    env_->Reset(0);
  }
  std::unique_ptr<Env> env_;
};

TEST_F(RenderTest, FixedCamerasMatchGoldenImages) {
  const bool regenerate = std::getenv("PSL_REGENERATE_GOLDEN") != nullptr;
  for (const char* cam : {"agentview", "frontview", "sideview", "birdview"}) {
    const Frame f = env_->Render({cam, 64, 64, true, false, false});
    const cv::Mat image = ToBgr(f);
    const auto path = kGoldenDir / (std::string(cam) + ".png");
    if (regenerate) {
      std::filesystem::create_directories(kGoldenDir);
      cv::imwrite(path.string(), image);
      continue;
    }
    const cv::Mat golden = cv::imread(path.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(golden.empty()) << "missing golden " << path << " (run with PSL_REGENERATE_GOLDEN=1)";
    cv::Mat diff;
    cv::absdiff(image, golden, diff);
    // Bit-identical on one machine (cmake/README.md, "Rendering"); the slack only absorbs llvmpipe rounding on other
    // CPUs: any scene or camera change moves far more pixels, by far more than 3 levels.
    double max_diff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
    EXPECT_LT(cv::countNonZero(diff.reshape(1)), diff.total() * 3 / 100) << cam << " differs from " << path;
    EXPECT_LE(max_diff, 3.0) << cam << " differs from " << path;
  }
}

TEST_F(RenderTest, RenderingIsDeterministic) {
  const Frame a = env_->Render({"agentview", 48, 40, true, true, true});
  const Frame b = env_->Render({"agentview", 48, 40, true, true, true});
  auto other = MakeMujocoEnv(MakeTableCubeTask());
  other->Reset(0);
  const Frame c = other->Render({"agentview", 48, 40, true, true, true});
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, c.rgb);
  EXPECT_EQ(a.depth_m, c.depth_m);
  EXPECT_EQ(a.seg, c.seg);
  EXPECT_EQ(a.rgb.size(), 48u * 40u * 3u);
}

// A pixel on the cube's top face, back-projected from metric depth, lands on the face within 2 mm.
TEST_F(RenderTest, DepthBackProjectsKnownPointWithin2mm) {
  const Eigen::Vector3d cube = env_->GetState().objects[0].pos_w;
  const Eigen::Vector3d top_center = cube + Eigen::Vector3d(0, 0, 0.02);
  for (const char* cam : {"agentview", "birdview", "frontview", "eye_in_hand"}) {
    const Frame f = env_->Render({cam, 160, 120, false, true, false});
    const Eigen::Vector2d uv = Project(f, top_center);
    const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
    ASSERT_TRUE(u >= 0 && u < f.width && v >= 0 && v < f.height) << cam;
    // Exact world point seen by that pixel: the ray meets the plane of the top face.
    const auto [origin, dir] = PixelRay(f, u, v);
    const Eigen::Vector3d expected = origin + dir * ((top_center.z() - origin.z()) / dir.z());
    ASSERT_LT((expected - top_center).head<2>().cwiseAbs().maxCoeff(), 0.02) << cam << ": pixel off the face";
    EXPECT_LT((BackProject(f, u, v) - expected).norm(), 0.002) << cam;
  }
}

TEST_F(RenderTest, SegmentationLabelsObjectRobotAndBackground) {
  const Frame f = env_->Render({"agentview", 128, 128, false, false, true});
  const Eigen::Vector2d uv = Project(f, env_->GetState().objects[0].pos_w + Eigen::Vector3d(0, 0, 0.02));
  EXPECT_EQ(f.seg[std::lround(uv.y()) * f.width + std::lround(uv.x())], 0);  // the cube is object 0
  const Eigen::Vector3d ee = Eigen::Map<const Eigen::Vector3d>(env_->data()->site_xpos + 3 * env_->ee_site_id());
  const Eigen::Vector2d uv_hand = Project(f, ee + Eigen::Vector3d(0, 0, 0.06));
  EXPECT_EQ(f.seg[std::lround(uv_hand.y()) * f.width + std::lround(uv_hand.x())], kSegRobot);
  EXPECT_EQ(f.seg[(f.height - 1) * f.width + 2], -1);  // table corner in view: arena
  int cube_pixels = 0;
  for (int s : f.seg) cube_pixels += s == 0;
  EXPECT_GT(cube_pixels, 10);
}

TEST_F(RenderTest, FramesOnlyWhenRequestedAndLargeFramesGrowTheBuffer) {
  EXPECT_TRUE(env_->Step(Eigen::VectorXd::Zero(7)).obs.frames.empty());
  EXPECT_THROW(env_->SetObservationCameras({{"no_such_camera"}}), std::invalid_argument);
  env_->SetObservationCameras({{"eye_in_hand", 84, 84, true, false, false}, {"agentview", 300, 200, true, true, true}});
  const Obs obs = env_->Step(Eigen::VectorXd::Zero(7)).obs;
  ASSERT_EQ(obs.frames.size(), 2u);
  const Frame& wrist = obs.frames.at("eye_in_hand");
  EXPECT_EQ(wrist.rgb.size(), 84u * 84u * 3u);
  EXPECT_TRUE(wrist.depth_m.empty());
  EXPECT_TRUE(wrist.seg.empty());
  const Frame& big = obs.frames.at("agentview");  // larger than the model's 256x256 offscreen buffer
  EXPECT_EQ(big.width, 300);
  EXPECT_EQ(big.depth_m.size(), 300u * 200u);
  EXPECT_EQ(big.seg.size(), 300u * 200u);
  EXPECT_GT(std::count(big.seg.begin(), big.seg.end(), 0), 50);  // the cube is drawn in the regrown buffer
  EXPECT_THROW(env_->Render({"agentview", 0, 10}), std::invalid_argument);
  env_->SetObservationCameras({});
  EXPECT_TRUE(env_->Step(Eigen::VectorXd::Zero(7)).obs.frames.empty());
}

TEST(Intrinsics, FovyGivesFocalLengthAndCentre) {
  const Eigen::Matrix3d k = IntrinsicsFromFovy(90.0, 100, 80);
  EXPECT_NEAR(k(1, 1), 40.0, 1e-9);  // half height / tan(45 deg)
  EXPECT_NEAR(k(0, 0), 40.0, 1e-9);
  EXPECT_NEAR(k(0, 2), 49.5, 1e-12);
  EXPECT_NEAR(k(1, 2), 39.5, 1e-12);
}

TEST(Depth, LinearizationInvertsTheProjection) {
  const double near_m = 0.02, far_m = 100.0, z = 1.7;
  // OpenGL depth buffer value of a point at distance z.
  const double d = (1.0 / near_m - 1.0 / z) / (1.0 / near_m - 1.0 / far_m);
  EXPECT_NEAR(LinearizeDepth(d, near_m, far_m), z, 1e-9);
  EXPECT_NEAR(LinearizeDepth(0.0, near_m, far_m), near_m, 1e-12);
  EXPECT_NEAR(LinearizeDepth(1.0, near_m, far_m), far_m, 1e-6);
}

}  // namespace
}  // namespace envs

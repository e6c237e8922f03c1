#include <gtest/gtest.h>
#include <random>

#include "methods/vision/mask_clean.h"
#include "methods/vision/pose_noise.h"

namespace {

vision::Mask Empty(int w, int h) { return vision::Mask{w, h, std::vector<uint8_t>(w * h, 0)}; }
void Fill(vision::Mask* m, int u0, int v0, int u1, int v1, uint8_t value) {
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) m->pixels[v * m->width + u] = value;
}

TEST(MaskClean, FillsHolesAndKeepsTheLargestComponent) {
  vision::Mask m = Empty(40, 30);
  Fill(&m, 5, 5, 25, 25, 1);   // big square
  Fill(&m, 10, 10, 12, 12, 0); // speckle hole inside it (1% of the area)
  Fill(&m, 32, 2, 35, 5, 1);   // small fragment
  const vision::Mask clean = vision::CleanMask(m);
  EXPECT_EQ(clean.Count(), 20 * 20);
  EXPECT_EQ(clean.pixels[11 * 40 + 11], 1);  // hole filled
  EXPECT_EQ(clean.pixels[3 * 40 + 33], 0);   // fragment dropped
}

TEST(MaskClean, LargeOpeningsStayOpen) {
  vision::Mask ring = Empty(40, 40);
  Fill(&ring, 5, 5, 35, 35, 1);
  Fill(&ring, 12, 12, 28, 28, 0);  // a nut's hole: 256 of 644 pixels
  const vision::Mask clean = vision::CleanMask(ring);
  EXPECT_EQ(clean.pixels[20 * 40 + 20], 0);
  EXPECT_EQ(clean.Count(), ring.Count());
}

// CleanMask works on the mask's bounding box: the answer must not depend on where the mask sits in the image,
// also when it touches the image border (random speckled blobs, holes and fragments, embedded at two offsets).
TEST(MaskClean, ResultDoesNotDependOnThePositionInTheImage) {
  std::mt19937_64 rng(11);
  std::bernoulli_distribution speck(0.08);
  for (int trial = 0; trial < 20; ++trial) {
    vision::Mask small = Empty(24, 20);
    Fill(&small, 2, 2, 18, 16, 1);
    Fill(&small, 20, 1, 23, 4, 1);  // a fragment at the edge
    for (uint8_t& p : small.pixels) if (speck(rng)) p = !p;
    vision::Mask big = Empty(64, 48);
    for (int v = 0; v < 20; ++v)
      for (int u = 0; u < 24; ++u) big.pixels[(v + 13) * 64 + u + 29] = small.pixels[v * 24 + u];
    const vision::Mask a = vision::CleanMask(small), b = vision::CleanMask(big);
    ASSERT_EQ(a.Count(), b.Count()) << "trial " << trial;
    for (int v = 0; v < 20; ++v)
      for (int u = 0; u < 24; ++u) ASSERT_EQ(a.pixels[v * 24 + u], b.pixels[(v + 13) * 64 + u + 29]) << trial;
  }
}

TEST(MaskClean, EmptyMaskStaysEmpty) { EXPECT_EQ(vision::CleanMask(Empty(8, 8)).Count(), 0); }

TEST(MaskClean, DilationGrowsBySquareRadius) {
  vision::Mask m = Empty(11, 11);
  m.pixels[5 * 11 + 5] = 1;
  EXPECT_EQ(vision::DilateMask(m, 2).Count(), 25);
}

TEST(PoseNoise, PoseNoiseShiftsTargetBySigma) {
  const vision::PositionNoise noise(0.02);
  std::mt19937_64 rng(123);
  const Eigen::Vector3d p(0.1, 0.2, 0.9);
  const int n = 4000;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = noise.Apply(p, &rng) - p;
    mean += d;
    sq += d.cwiseProduct(d);
  }
  mean /= n;
  sq /= n;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(mean[k], 0.0, 4 * 0.02 / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sq[k]), 0.02, 0.02 * 0.05);
  }
}

TEST(PoseNoise, ZeroSigmaPassesThroughAndSameSeedRepeats) {
  std::mt19937_64 rng(1);
  const Eigen::Vector3d p(0.3, -0.1, 1.0);
  EXPECT_EQ(vision::PositionNoise(0).Apply(p, &rng), p);
  std::mt19937_64 a(9), b(9);
  EXPECT_EQ(vision::PositionNoise(0.01).Apply(p, &a), vision::PositionNoise(0.01).Apply(p, &b));
}

TEST(PoseNoise, NegativeSigmaIsRejected) { EXPECT_THROW(vision::PositionNoise(-0.1), std::invalid_argument); }

}  // namespace

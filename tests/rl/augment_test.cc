#include "methods/rl/augment.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace methods::rl {
namespace {

// Reference: build the replicate-padded image explicitly, then cut the window at (dx, dy).
std::vector<uint8_t> PadThenCrop(const std::vector<uint8_t>& img, int h, int w, int c, int pad, int dx, int dy) {
  const int ph = h + 2 * pad, pw = w + 2 * pad;
  std::vector<uint8_t> padded(ph * pw * c);
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      const int sy = std::min(std::max(y - pad, 0), h - 1), sx = std::min(std::max(x - pad, 0), w - 1);
      for (int k = 0; k < c; ++k) padded[(y * pw + x) * c + k] = img[(sy * w + sx) * c + k];
    }
  std::vector<uint8_t> out(h * w * c);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k) out[(y * w + x) * c + k] = padded[((y + dy) * pw + (x + dx)) * c + k];
  return out;
}

TEST(ShiftCropStack, EqualsPaddedCropForEveryOffset) {
  const int h = 12, w = 10, c = 3, pad = 4;
  std::mt19937 rng(7);
  std::vector<uint8_t> a(h * w * c), b(h * w * c);
  for (auto& v : a) v = static_cast<uint8_t>(rng());
  for (auto& v : b) v = static_cast<uint8_t>(rng());
  const uint8_t* frames[2] = {a.data(), b.data()};
  std::vector<uint8_t> out(h * w * c * 2);
  for (int dy = 0; dy <= 2 * pad; ++dy)
    for (int dx = 0; dx <= 2 * pad; ++dx) {
      ShiftCropStack(frames, 2, h, w, c, pad, dx, dy, out.data());
      const auto ra = PadThenCrop(a, h, w, c, pad, dx, dy), rb = PadThenCrop(b, h, w, c, pad, dx, dy);
      for (int p = 0; p < h * w; ++p)
        for (int k = 0; k < c; ++k) {
          ASSERT_EQ(out[p * 2 * c + k], ra[p * c + k]) << "dx " << dx << " dy " << dy;
          ASSERT_EQ(out[p * 2 * c + c + k], rb[p * c + k]) << "dx " << dx << " dy " << dy;
        }
    }
}

TEST(ShiftCropStack, ZeroShiftIsIdentityWindow) {
  const int h = 5, w = 4, c = 3;
  std::vector<uint8_t> a(h * w * c);
  for (size_t i = 0; i < a.size(); ++i) a[i] = static_cast<uint8_t>(i);
  const uint8_t* frames[1] = {a.data()};
  std::vector<uint8_t> out(a.size());
  ShiftCropStack(frames, 1, h, w, c, 4, 4, 4, out.data());  // centre of [0, 8]: no shift
  EXPECT_EQ(out, a);
  ShiftCropStack(frames, 1, h, w, c, 0, 0, 0, out.data());
  EXPECT_EQ(out, a);
}

}  // namespace
}  // namespace methods::rl

#include "methods/rl/augment.h"

#include <algorithm>
#include <cstring>

namespace methods::rl {

void ShiftCropStack(const uint8_t* const* frames, int stack, int height, int width, int channels, int pad, int dx,
                    int dy, uint8_t* out) {
  const int out_c = stack * channels;
  for (int y = 0; y < height; ++y) {
    const int sy = std::clamp(y + dy - pad, 0, height - 1);
    uint8_t* row = out + static_cast<int64_t>(y) * width * out_c;
    for (int x = 0; x < width; ++x) {
      const int sx = std::clamp(x + dx - pad, 0, width - 1);
      const int64_t src = (static_cast<int64_t>(sy) * width + sx) * channels;
      uint8_t* px = row + static_cast<int64_t>(x) * out_c;
      for (int s = 0; s < stack; ++s) std::memcpy(px + s * channels, frames[s] + src, channels);
    }
  }
}

}  // namespace methods::rl

// Random-shift augmentation (DrQ-v2; methods/rl/README.md, "DrQ-v2 as the official code writes it") as an integer crop
// on uint8: pad by `pad` pixels with replicated edges, then take the original-size window at offset (dx, dy) in [0,
// 2*pad]. DrQ-v2's bilinear grid_sample lands on pixel centres, so this equals it exactly, at a fraction of the cost.
#pragma once

#include <cstdint>

namespace methods::rl {

// Writes `stack` HWC frames (frames[0] oldest) side by side on the channel axis, shifted by (dx, dy):
//   out[y][x][s*channels + c] = frames[s][clamp(y + dy - pad)][clamp(x + dx - pad)][c]
// out holds height x width x (stack * channels) bytes. pad = 0, dx = dy = 0 is a plain stack.
void ShiftCropStack(const uint8_t* const* frames, int stack, int height, int width, int channels, int pad, int dx,
                    int dy, uint8_t* out);

}  // namespace methods::rl

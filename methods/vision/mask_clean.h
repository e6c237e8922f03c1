// Segmentation-mask cleanup (paper App. D.2, "Segmentation"): fill holes, keep the largest connected part.
// The renderer's segmentation stands in for SAM, so the input mask is exact up to occlusion; the cleanup is
// kept because a learned segmenter needs it and because thin occluders split masks into fragments.
#pragma once

#include <cstdint>
#include <vector>

namespace vision {

// A binary image, row-major, rows top-down; nonzero = inside.
struct Mask {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // height x width
  int Count() const;            // number of nonzero pixels
};

// Pixels whose segmentation id equals `id` (seg is height x width, as envs::Frame::seg).
Mask MaskOfId(const std::vector<int32_t>& seg, int width, int height, int32_t id);
// Fills holes (background regions not connected to the image border) of at most max_hole_fraction of the mask's
// area (larger ones are real openings, e.g. a nut's ring) and keeps only the largest 8-connected component.
// An empty mask stays empty.
Mask CleanMask(const Mask& mask, double max_hole_fraction = 0.02);
// Grows the mask by `radius_px` pixels (square structuring element); 0 returns the mask unchanged.
Mask DilateMask(const Mask& mask, int radius_px);

}  // namespace vision

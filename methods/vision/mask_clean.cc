#include "methods/vision/mask_clean.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include <fmt/format.h>

namespace vision {
namespace {

cv::Mat ToMat(const Mask& mask) {
  if (static_cast<int>(mask.pixels.size()) != mask.width * mask.height)
    throw std::invalid_argument(fmt::format("vision::Mask: {} pixels for a {}x{} image", mask.pixels.size(),
                                            mask.width, mask.height));
  cv::Mat mat(mask.height, mask.width, CV_8UC1);
  for (int i = 0; i < mask.width * mask.height; ++i) mat.data[i] = mask.pixels[i] ? 255 : 0;
  return mat;
}

Mask FromMat(const cv::Mat& mat) {
  Mask mask{mat.cols, mat.rows, std::vector<uint8_t>(mat.total())};
  for (size_t i = 0; i < mat.total(); ++i) mask.pixels[i] = mat.data[i] ? 1 : 0;
  return mask;
}

// Background pixels not reachable from the border are holes; holes up to max_hole_fraction of the mask's area
// are filled (segmentation speckle), larger ones are real openings (a nut's ring) and stay.
cv::Mat FillHoles(const cv::Mat& mat, double max_hole_fraction) {
  cv::Mat padded;
  cv::copyMakeBorder(mat, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128));
  const cv::Mat holes = padded(cv::Rect(1, 1, mat.cols, mat.rows)) == 0;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(holes, labels, stats, centroids, 4, CV_32S);
  const double max_area = max_hole_fraction * cv::countNonZero(mat);
  cv::Mat filled = mat.clone();
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) <= max_area) filled.setTo(255, labels == i);
  return filled;
}

cv::Mat LargestComponent(const cv::Mat& mat) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mat, labels, stats, centroids, 8, CV_32S);
  if (n <= 1) return mat.clone();
  int best = 1;
  for (int i = 2; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  cv::Mat out = (labels == best);
  return out;
}

}  // namespace

int Mask::Count() const { return static_cast<int>(std::count_if(pixels.begin(), pixels.end(), [](uint8_t p) { return p != 0; })); }

Mask MaskOfId(const std::vector<int32_t>& seg, int width, int height, int32_t id) {
  if (static_cast<int>(seg.size()) != width * height)
    throw std::invalid_argument(fmt::format("vision::MaskOfId: segmentation has {} pixels, expected {}x{}",
                                            seg.size(), width, height));
  Mask mask{width, height, std::vector<uint8_t>(seg.size())};
  for (size_t i = 0; i < seg.size(); ++i) mask.pixels[i] = seg[i] == id ? 1 : 0;
  return mask;
}

Mask CleanMask(const Mask& mask, double max_hole_fraction) {
  // Only the mask's bounding box grown by one pixel is processed: outside it everything is background that a
  // straight line joins to the border, so holes and components inside come out as on the whole image.
  const cv::Mat mat = ToMat(mask);
  const cv::Rect box = cv::boundingRect(mat);
  if (box.area() == 0) return mask;
  const cv::Rect roi = (box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, mat.cols, mat.rows);
  const cv::Mat cleaned = LargestComponent(FillHoles(mat(roi).clone(), max_hole_fraction));
  cv::Mat out = cv::Mat::zeros(mat.size(), CV_8UC1);
  cleaned.copyTo(out(roi));
  return FromMat(out);
}

Mask DilateMask(const Mask& mask, int radius_px) {
  if (radius_px <= 0) return mask;
  cv::Mat out;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * radius_px + 1, 2 * radius_px + 1));
  cv::dilate(ToMat(mask), out, kernel);
  return FromMat(out);
}

}  // namespace vision

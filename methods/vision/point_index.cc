#include "methods/vision/point_index.h"

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/matrix.h>
#include <flann/util/result_set.h>
#include <nanoflann.hpp>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace vision {
namespace {

using Distance = flann::L2_Simple<float>;
using Index = flann::KDTreeSingleIndex<Distance>;

// Records only whether some point came within the radius; once one has, the search prunes everything else.
class AnyResultSet final : public flann::ResultSet<float> {
 public:
  explicit AnyResultSet(float radius_sq) : radius_sq_(radius_sq) {}
  bool full() const override { return true; }
  void addPoint(float dist, size_t) override { found_ = found_ || dist < radius_sq_; }
  float worstDist() const override { return found_ ? -1.0f : radius_sq_; }
  bool found() const { return found_; }

 private:
  float radius_sq_;
  bool found_ = false;
};

// Every point within the radius, into a caller's buffer.
class WithinResultSet final : public flann::ResultSet<float> {
 public:
  WithinResultSet(float radius_sq, std::vector<size_t>* out) : radius_sq_(radius_sq), out_(out) {}
  bool full() const override { return true; }
  void addPoint(float dist, size_t index) override {
    if (dist < radius_sq_) out_->push_back(index);
  }
  float worstDist() const override { return radius_sq_; }

 private:
  float radius_sq_;
  std::vector<size_t>* out_;
};

// The cloud as nanoflann reads it: float rows of 3.
struct FloatRows {
  const std::vector<float>* xyz;
  size_t kdtree_get_point_count() const { return xyz->size() / 3; }
  float kdtree_get_pt(size_t i, size_t dim) const { return (*xyz)[3 * i + dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

}  // namespace

struct PointIndex::Tree {
  explicit Tree(flann::Matrix<float> data) : index(data, flann::KDTreeSingleIndexParams(15)) { index.buildIndex(); }
  Index index;
  flann::SearchParams params{-1, 0.0f};  // exact
};

PointIndex::PointIndex(const Points& points) {
  xyz_.reserve(3 * points.size());
  for (const Eigen::Vector3d& p : points) {
    xyz_.push_back(static_cast<float>(p.x()));
    xyz_.push_back(static_cast<float>(p.y()));
    xyz_.push_back(static_cast<float>(p.z()));
  }
  if (!points.empty()) tree_ = std::make_unique<Tree>(flann::Matrix<float>(xyz_.data(), points.size(), 3));
}

PointIndex::~PointIndex() = default;

bool PointIndex::AnyWithin(const Eigen::Vector3d& p, double radius) const {
  if (!tree_) return false;
  const float q[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
  AnyResultSet result(static_cast<float>(radius * radius));
  tree_->index.findNeighbors(result, q, tree_->params);
  return result.found();
}

void PointIndex::Within(const Eigen::Vector3d& p, double radius, std::vector<size_t>* out) const {
  out->clear();
  if (!tree_) return;
  const float q[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
  WithinResultSet result(static_cast<float>(radius * radius), out);
  tree_->index.findNeighbors(result, q, tree_->params);
}

std::vector<int> StatisticalInliers(const Points& points, int k, double std_mul) {
  if (k < 1) throw std::invalid_argument(fmt::format("vision::StatisticalInliers: k = {} must be >= 1", k));
  std::vector<int> kept;
  if (static_cast<int>(points.size()) <= k) {
    for (size_t i = 0; i < points.size(); ++i) kept.push_back(static_cast<int>(i));
    return kept;
  }
  // PCL's two passes: mean distance to the k neighbours (the query itself is the nearest, skipped), then the
  // cloud's mean and sample standard deviation of those means. The k nearest of every point come from
  // nanoflann's k-d tree: the same exact distances as FLANN's (the squared sum in float, in the same order), but
  // its search is a template over the result set where FLANN's calls it through virtual functions, and one query
  // per point of a 10-20k point scene made this search the largest part of the Sequencing Module's vision
  // estimate (methods/seq/README.md, "Cost").
  std::vector<float> xyz;
  xyz.reserve(3 * points.size());
  for (const Eigen::Vector3d& p : points)
    for (int d = 0; d < 3; ++d) xyz.push_back(static_cast<float>(p[d]));
  using Metric = nanoflann::L2_Simple_Adaptor<float, FloatRows>;
  const FloatRows rows{&xyz};
  nanoflann::KDTreeSingleIndexAdaptor<Metric, FloatRows, 3, uint32_t> tree(3, rows,
                                                                         nanoflann::KDTreeSingleIndexAdaptorParams(15));  // the constructor builds it
  std::vector<float> distances(points.size()), d2(k + 1);
  std::vector<uint32_t> idx(k + 1);
  for (size_t i = 0; i < points.size(); ++i) {
    nanoflann::KNNResultSet<float, uint32_t> result(k + 1);
    result.init(idx.data(), d2.data());
    tree.findNeighbors(result, xyz.data() + 3 * i, nanoflann::SearchParams());
    double sum = 0.0;
    for (size_t j = 1; j < result.size(); ++j) sum += std::sqrt(d2[j]);
    distances[i] = static_cast<float>(sum / k);
  }
  double sum = 0, sq_sum = 0;
  for (const float d : distances) {
    sum += d;
    sq_sum += d * d;
  }
  const double n = static_cast<double>(points.size());
  const double threshold = sum / n + std_mul * std::sqrt((sq_sum - sum * sum / n) / (n - 1));
  for (size_t i = 0; i < points.size(); ++i)
    if (!(distances[i] > threshold)) kept.push_back(static_cast<int>(i));
  return kept;
}

}  // namespace vision

// The pose-noise layer of the noise ablation (paper Table 3; a layer on the estimate): isotropic Gaussian noise added to a
// clean position estimate, with the caller's generator. Estimators, IK and planners never see it.
#pragma once

#include <Eigen/Core>
#include <random>

namespace vision {

class PositionNoise {
 public:
  // sigma: standard deviation per axis, m (>= 0; 0 passes positions through). Throws std::invalid_argument otherwise.
  explicit PositionNoise(double sigma);
  // position + N(0, sigma^2 I), drawing three normals from `rng`.
  Eigen::Vector3d Apply(const Eigen::Vector3d& position, std::mt19937_64* rng) const;
  double sigma() const { return sigma_; }

 private:
  double sigma_{0};
};

}  // namespace vision

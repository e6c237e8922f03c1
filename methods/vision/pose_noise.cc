#include "methods/vision/pose_noise.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace vision {

PositionNoise::PositionNoise(double sigma) : sigma_(sigma) {
  if (!(sigma >= 0) || !std::isfinite(sigma))
    throw std::invalid_argument(fmt::format("vision::PositionNoise: sigma = {} must be a finite value >= 0 (m)", sigma));
}

Eigen::Vector3d PositionNoise::Apply(const Eigen::Vector3d& position, std::mt19937_64* rng) const {
  if (sigma_ == 0) return position;
  std::normal_distribution<double> normal(0.0, sigma_);
  Eigen::Vector3d noisy = position;
  for (int k = 0; k < 3; ++k) noisy[k] += normal(*rng);
  return noisy;
}

}  // namespace vision

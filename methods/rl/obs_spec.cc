#include "methods/rl/obs_spec.h"

#include <fmt/format.h>

#include <stdexcept>

namespace methods::rl {

void ObsSpec::Validate() const {
  const bool state = state_dim > 0;
  if (state == pixels())
    throw std::invalid_argument(fmt::format("ObsSpec {}: exactly one of state_dim or channels must be positive",
                                            ToString()));
  if (pixels() && (height <= 0 || width <= 0))
    throw std::invalid_argument(fmt::format("ObsSpec {}: pixel observations need positive height and width",
                                            ToString()));
  if (frame_stack < 1) throw std::invalid_argument(fmt::format("ObsSpec {}: frame_stack must be >= 1", ToString()));
}

std::string ObsSpec::ToString() const {
  if (!pixels()) return fmt::format("state[{}]", state_dim);
  return fmt::format("pixels[{}x{}x{} stack {}]", height, width, channels, frame_stack);
}

}  // namespace methods::rl

// The last k observations of the running episode, as the network input for acting (the replay rebuilds the
// same stacks by index for training). At reset the first frame fills every slot, as DrQ-v2 does.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "methods/rl/obs_spec.h"

namespace methods::rl {

class FrameStack {
 public:
  explicit FrameStack(const ObsSpec& spec) : spec_(spec) {}
  void Reset(const Observation& first);
  void Push(const Observation& obs);
  const float* state() const { return state_.data(); }
  // H x W x (channels * frame_stack), oldest frame first.
  const uint8_t* pixels() const { return stacked_.data(); }

 private:
  void Restack();
  ObsSpec spec_;
  std::deque<std::vector<uint8_t>> frames_;
  std::vector<float> state_;
  std::vector<uint8_t> stacked_;
};

}  // namespace methods::rl

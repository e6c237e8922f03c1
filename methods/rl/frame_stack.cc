#include "methods/rl/frame_stack.h"

#include "methods/rl/augment.h"

namespace methods::rl {

void FrameStack::Reset(const Observation& first) {
  frames_.clear();
  if (spec_.pixels())
    for (int k = 0; k < spec_.frame_stack; ++k) frames_.push_back(first.frame);
  state_ = first.state;
  Restack();
}

void FrameStack::Push(const Observation& obs) {
  if (spec_.pixels()) {
    frames_.pop_front();
    frames_.push_back(obs.frame);
  }
  state_ = obs.state;
  Restack();
}

void FrameStack::Restack() {
  if (!spec_.pixels()) return;
  stacked_.resize(spec_.frame_bytes() * spec_.frame_stack);
  const uint8_t* ptrs[16];
  for (int k = 0; k < spec_.frame_stack; ++k) ptrs[k] = frames_[k].data();
  ShiftCropStack(ptrs, spec_.frame_stack, spec_.height, spec_.width, spec_.channels, 0, 0, 0, stacked_.data());
}

}  // namespace methods::rl

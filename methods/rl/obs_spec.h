// What the learner sees: either a state vector or uint8 camera frames (stacked by the replay, by index).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace methods::rl {

// Shape of one observation as stored once per time step.
struct ObsSpec {
  int state_dim = 0;    // length of the float state vector; 0 for pixel observations
  int height = 0;       // frame rows (pixel observations), 0 for state
  int width = 0;        // frame columns
  int channels = 0;     // channels of one time step's frame, HWC: 3 per camera (wrist+fixed: 6)
  int frame_stack = 1;  // frames fed to the network (DrQ-v2: 3); 1 for state observations

  bool pixels() const { return channels > 0; }
  int64_t frame_bytes() const { return int64_t{height} * width * channels; }
  // Channels of the network input: channels x frame_stack.
  int stacked_channels() const { return channels * frame_stack; }
  // Checks the spec is either a state or a pixel spec; throws std::invalid_argument naming the field.
  void Validate() const;
  std::string ToString() const;
};

// One time step's observation: `state` (state_dim floats) or `frame` (height x width x channels, uint8).
struct Observation {
  std::vector<float> state;
  std::vector<uint8_t> frame;
};

}  // namespace methods::rl

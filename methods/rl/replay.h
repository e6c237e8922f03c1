// Replay for off-policy learning (DrQ-v2's replay_buffer.py, as a ring): every time step is stored once
// (pixel frames as uint8, state vectors as floats); frame stacks are rebuilt by index at sampling time, and
// n-step returns are computed at sampling time. Terminated (true terminal: no bootstrap) and truncated
// (time limit, stage end: bootstrap) are kept apart. When full, the oldest steps are overwritten (FIFO).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "methods/rl/obs_spec.h"

namespace methods::rl {

using Rng = std::mt19937_64;

// A sampled minibatch, laid out for the network (row-major, batch first).
struct Batch {
  int size = 0;
  std::vector<float> obs_state, next_state;      // size x state_dim (state observations)
  std::vector<uint8_t> obs_pixels, next_pixels;  // size x H x W x (channels*frame_stack), augmented (pixels)
  std::vector<float> action;                     // size x action_dim
  std::vector<float> reward;                     // size: n-step discounted reward sum R
  std::vector<float> discount;                   // size: D = gamma^k, or 0 when the window hit a terminal state
  double mean_age = 0;                           // mean of (newest step - sampled step), in stored steps
};

class ReplayBuffer {
 public:
  // capacity: time steps kept (each stores one observation and the action/reward that led to it).
  ReplayBuffer(const ObsSpec& spec, int action_dim, int64_t capacity);
  ReplayBuffer(const ReplayBuffer&) = delete;
  ReplayBuffer& operator=(const ReplayBuffer&) = delete;

  // Capacity that fits `memory_gb` for this spec and action size, never above `capacity`.
  static int64_t CapacityFor(const ObsSpec& spec, int action_dim, int64_t capacity, double memory_gb);

  // Starts an episode with its first observation.
  void AddFirst(const Observation& obs);
  // Appends the step that `action` led to. terminated: true terminal state (no bootstrap); truncated: the
  // episode ends here but the value bootstraps (time limit). success: the task's success test held during the
  // step (kept only for diagnostics: SuccessShare). Throws std::logic_error before AddFirst.
  void Add(const std::vector<float>& action, float reward, bool terminated, bool truncated, const Observation& obs,
           bool success = false);

  // Transitions that can be sampled right now (steps that are not an episode's first and still stored).
  int64_t transitions() const { return transitions_in_store_; }
  int64_t total_steps() const { return total_; }
  // Share of the stored transitions whose step met the task's success test (0 when none is stored).
  double SuccessShare() const;
  int64_t capacity() const { return capacity_; }
  const ObsSpec& spec() const { return spec_; }

  // Samples `batch_size` transitions uniformly, with n-step returns (the window stops early at an episode end
  // or at the newest stored step) and, for pixels, frame stacks shifted by a random offset in [0, 2*pad].
  // Throws std::logic_error when nothing can be sampled.
  // out->mean_age is the mean age of the sampled start steps, in steps before the newest one.
  void Sample(int batch_size, int nstep, double gamma, int pad, Rng* rng, Batch* out) const;

  // The frame stack (or state) of stored step `g` (global index), as the network sees it without augmentation.
  void StackedObservation(int64_t g, std::vector<float>* state, std::vector<uint8_t>* pixels) const;

  // Binary dump of the stored steps; Load checks spec, action size and capacity match. Throw on I/O errors.
  void Save(const std::string& path) const;
  void Load(const std::string& path);

 private:
  int64_t Slot(int64_t g) const { return g % capacity_; }
  bool Stored(int64_t g) const { return g >= 0 && g < total_ && g >= total_ - capacity_; }
  bool SampleableStart(int64_t g) const;
  void CopyObs(int64_t g, int pad, int dx, int dy, float* state, uint8_t* pixels) const;

  ObsSpec spec_;
  int action_dim_ = 0;
  int64_t capacity_ = 0;
  int64_t total_ = 0;                 // steps ever added (global index of the next step)
  int64_t transitions_in_store_ = 0;  // stored steps that are not first steps
  int64_t successes_in_store_ = 0;    // stored steps with success set
  int64_t episode_start_ = -1;        // global index of the current episode's first step
  bool episode_open_ = false;
  std::vector<uint8_t> frames_;       // capacity x frame_bytes
  std::vector<float> states_;         // capacity x state_dim
  std::vector<float> actions_;        // capacity x action_dim: action that led to this step
  std::vector<float> rewards_;        // capacity: reward of that action
  std::vector<uint8_t> terminal_;     // capacity: 1 when this step is a true terminal state
  std::vector<uint8_t> last_;         // capacity: 1 when this step ends its episode (terminated or truncated)
  std::vector<uint8_t> success_;      // capacity: 1 when the task's success test held during this step
  std::vector<int64_t> ep_start_;     // capacity: global index of the step's episode start
};

}  // namespace methods::rl

#include "methods/rl/replay.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "methods/rl/augment.h"

namespace methods::rl {

ReplayBuffer::ReplayBuffer(const ObsSpec& spec, int action_dim, int64_t capacity)
    : spec_(spec), action_dim_(action_dim), capacity_(capacity) {
  spec_.Validate();
  if (capacity_ < 2) throw std::invalid_argument(fmt::format("replay capacity {} is below 2", capacity_));
  if (action_dim_ <= 0) throw std::invalid_argument(fmt::format("replay action_dim {} must be positive", action_dim_));
  frames_.resize(static_cast<size_t>(capacity_ * spec_.frame_bytes()));
  states_.resize(static_cast<size_t>(capacity_ * spec_.state_dim));
  actions_.resize(static_cast<size_t>(capacity_ * action_dim_));
  rewards_.resize(capacity_);
  terminal_.resize(capacity_);
  last_.resize(capacity_);
  success_.resize(capacity_);
  ep_start_.resize(capacity_);
}

double ReplayBuffer::SuccessShare() const {
  return transitions_in_store_ > 0 ? static_cast<double>(successes_in_store_) / static_cast<double>(transitions_in_store_)
                                   : 0.0;
}

int64_t ReplayBuffer::CapacityFor(const ObsSpec& spec, int action_dim, int64_t capacity, double memory_gb) {
  const int64_t per_step = spec.frame_bytes() + 4 * (spec.state_dim + action_dim + 1) + 2 + 8;
  const auto fit = static_cast<int64_t>(memory_gb * 1e9 / static_cast<double>(per_step));
  return std::max<int64_t>(2, std::min(capacity, fit));
}

void ReplayBuffer::AddFirst(const Observation& obs) {
  if (episode_open_) last_[Slot(total_ - 1)] = 1;  // an unfinished episode ends here (bootstraps)
  episode_start_ = total_;
  episode_open_ = true;
  Add(std::vector<float>(action_dim_, 0.0f), 0.0f, false, false, obs);
}

void ReplayBuffer::Add(const std::vector<float>& action, float reward, bool terminated, bool truncated,
                       const Observation& obs, bool success) {
  if (!episode_open_) throw std::logic_error("ReplayBuffer::Add before AddFirst (no open episode)");
  if (static_cast<int>(action.size()) != action_dim_)
    throw std::invalid_argument(fmt::format("replay: action has {} values, expected {}", action.size(), action_dim_));
  if (spec_.pixels() && static_cast<int64_t>(obs.frame.size()) != spec_.frame_bytes())
    throw std::invalid_argument(fmt::format("replay: frame has {} bytes, expected {} ({})", obs.frame.size(),
                                            spec_.frame_bytes(), spec_.ToString()));
  if (!spec_.pixels() && static_cast<int>(obs.state.size()) != spec_.state_dim)
    throw std::invalid_argument(fmt::format("replay: state has {} values, expected {}", obs.state.size(),
                                            spec_.state_dim));
  const int64_t g = total_, s = Slot(g);
  // The step being overwritten leaves the store; it counted as a transition unless it was a first step.
  if (g >= capacity_ && ep_start_[s] != g - capacity_) --transitions_in_store_;
  if (g >= capacity_ && success_[s]) --successes_in_store_;
  if (spec_.pixels()) std::memcpy(&frames_[s * spec_.frame_bytes()], obs.frame.data(), spec_.frame_bytes());
  else std::copy(obs.state.begin(), obs.state.end(), states_.begin() + s * spec_.state_dim);
  std::copy(action.begin(), action.end(), actions_.begin() + s * action_dim_);
  rewards_[s] = reward;
  terminal_[s] = terminated ? 1 : 0;
  last_[s] = (terminated || truncated) ? 1 : 0;
  success_[s] = success ? 1 : 0;
  successes_in_store_ += success ? 1 : 0;
  ep_start_[s] = episode_start_;
  if (g != episode_start_) ++transitions_in_store_;
  ++total_;
  if (terminated || truncated) episode_open_ = false;
}

// A transition starting at step g (action g applied to observation g-1) needs g to be no first step, and
// every frame of the observation's stack still stored.
bool ReplayBuffer::SampleableStart(int64_t g) const {
  if (!Stored(g) || ep_start_[Slot(g)] == g) return false;
  const int64_t oldest = std::max(ep_start_[Slot(g)], g - 1 - (spec_.frame_stack - 1));
  return Stored(oldest) && ep_start_[Slot(oldest)] == ep_start_[Slot(g)];
}

void ReplayBuffer::CopyObs(int64_t g, int pad, int dx, int dy, float* state, uint8_t* pixels) const {
  if (!spec_.pixels()) {
    std::copy_n(states_.begin() + Slot(g) * spec_.state_dim, spec_.state_dim, state);
    return;
  }
  const int64_t start = ep_start_[Slot(g)];
  const uint8_t* stack[16];
  for (int k = 0; k < spec_.frame_stack; ++k) {
    const int64_t src = std::max(start, g - (spec_.frame_stack - 1 - k));  // reset frame repeats at the start
    stack[k] = &frames_[Slot(src) * spec_.frame_bytes()];
  }
  ShiftCropStack(stack, spec_.frame_stack, spec_.height, spec_.width, spec_.channels, pad, dx, dy, pixels);
}

void ReplayBuffer::StackedObservation(int64_t g, std::vector<float>* state, std::vector<uint8_t>* pixels) const {
  if (!Stored(g)) throw std::out_of_range(fmt::format("replay: step {} is not stored", g));
  state->resize(spec_.state_dim);
  pixels->resize(spec_.pixels() ? spec_.frame_bytes() * spec_.frame_stack : 0);
  CopyObs(g, 0, 0, 0, state->data(), pixels->data());
}

void ReplayBuffer::Sample(int batch_size, int nstep, double gamma, int pad, Rng* rng, Batch* out) const {
  if (transitions_in_store_ <= 0) throw std::logic_error("replay: no transition to sample yet");
  const int64_t lo = std::max<int64_t>(1, total_ - capacity_);
  std::uniform_int_distribution<int64_t> pick(lo, total_ - 1);
  std::uniform_int_distribution<int> shift(0, 2 * pad);
  const int64_t obs_px = spec_.pixels() ? spec_.frame_bytes() * spec_.frame_stack : 0;
  out->size = batch_size;
  out->obs_state.resize(static_cast<size_t>(batch_size) * spec_.state_dim);
  out->next_state.resize(out->obs_state.size());
  out->obs_pixels.resize(static_cast<size_t>(batch_size * obs_px));
  out->next_pixels.resize(out->obs_pixels.size());
  out->action.resize(static_cast<size_t>(batch_size) * action_dim_);
  out->reward.resize(batch_size);
  out->discount.resize(batch_size);
  double age_sum = 0;
  for (int b = 0; b < batch_size; ++b) {
    int64_t g = pick(*rng);
    for (int tries = 0; !SampleableStart(g); ++tries) {
      if (tries > 10000) throw std::logic_error("replay: found no sampleable transition in 10000 draws");
      g = pick(*rng);
    }
    age_sum += static_cast<double>(total_ - 1 - g);
    // n-step window g .. g+k-1, stopping after a step that ends the episode or at the newest step.
    double ret = 0, disc = 1;
    int64_t end = g;
    for (int k = 0; k < nstep && end < total_; ++k, ++end) {
      ret += disc * rewards_[Slot(end)];
      disc *= gamma;
      if (terminal_[Slot(end)]) disc = 0;
      if (last_[Slot(end)]) {
        ++end;
        break;
      }
    }
    out->reward[b] = static_cast<float>(ret);
    out->discount[b] = static_cast<float>(disc);
    std::copy_n(actions_.begin() + Slot(g) * action_dim_, action_dim_, out->action.begin() + b * action_dim_);
    float* os = out->obs_state.data() + static_cast<int64_t>(b) * spec_.state_dim;
    float* ns = out->next_state.data() + static_cast<int64_t>(b) * spec_.state_dim;
    uint8_t* op = out->obs_pixels.data() + b * obs_px;
    uint8_t* np = out->next_pixels.data() + b * obs_px;
    // obs and next_obs get independent shifts (DrQ-v2 augments them separately).
    const int dx0 = spec_.pixels() ? shift(*rng) : 0, dy0 = spec_.pixels() ? shift(*rng) : 0;
    const int dx1 = spec_.pixels() ? shift(*rng) : 0, dy1 = spec_.pixels() ? shift(*rng) : 0;
    CopyObs(g - 1, pad, dx0, dy0, os, op);
    CopyObs(end - 1, pad, dx1, dy1, ns, np);
  }
  out->mean_age = age_sum / batch_size;
}

namespace {
constexpr uint64_t kMagic = 0x32594c5045525350ull;  // "PSREPLY2" (v2 added the success flags)

template <typename T>
void WriteVec(std::ofstream& f, const std::vector<T>& v, int64_t n_items, int64_t item) {
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n_items * item * sizeof(T)));
}
template <typename T>
void ReadVec(std::ifstream& f, std::vector<T>* v, int64_t n_items, int64_t item) {
  f.read(reinterpret_cast<char*>(v->data()), static_cast<std::streamsize>(n_items * item * sizeof(T)));
}
}  // namespace

void ReplayBuffer::Save(const std::string& path) const {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("replay: cannot write '{}'", path));
  const int64_t header[] = {static_cast<int64_t>(kMagic), spec_.state_dim, spec_.height, spec_.width,
                            spec_.channels, spec_.frame_stack, action_dim_, capacity_, total_,
                            transitions_in_store_, episode_start_, episode_open_ ? 1 : 0, successes_in_store_};
  f.write(reinterpret_cast<const char*>(header), sizeof(header));
  const int64_t n = std::min(total_, capacity_);  // slots in use are 0 .. n-1
  WriteVec(f, frames_, n, spec_.frame_bytes());
  WriteVec(f, states_, n, spec_.state_dim);
  WriteVec(f, actions_, n, action_dim_);
  WriteVec(f, rewards_, n, 1);
  WriteVec(f, terminal_, n, 1);
  WriteVec(f, last_, n, 1);
  WriteVec(f, success_, n, 1);
  WriteVec(f, ep_start_, n, 1);
  if (!f) throw std::runtime_error(fmt::format("replay: write to '{}' failed", path));
}

void ReplayBuffer::Load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("replay: cannot read '{}'", path));
  int64_t h[13] = {};
  f.read(reinterpret_cast<char*>(h), sizeof(h));
  const int64_t want[] = {static_cast<int64_t>(kMagic), spec_.state_dim, spec_.height, spec_.width,
                          spec_.channels, spec_.frame_stack, action_dim_, capacity_};
  if (!f || !std::equal(std::begin(want), std::end(want), h))
    throw std::runtime_error(fmt::format("replay: '{}' does not match this buffer ({}, action {}, capacity {})", path,
                                         spec_.ToString(), action_dim_, capacity_));
  total_ = h[8];
  transitions_in_store_ = h[9];
  episode_start_ = h[10];
  episode_open_ = h[11] != 0;
  successes_in_store_ = h[12];
  const int64_t n = std::min(total_, capacity_);
  ReadVec(f, &frames_, n, spec_.frame_bytes());
  ReadVec(f, &states_, n, spec_.state_dim);
  ReadVec(f, &actions_, n, action_dim_);
  ReadVec(f, &rewards_, n, 1);
  ReadVec(f, &terminal_, n, 1);
  ReadVec(f, &last_, n, 1);
  ReadVec(f, &success_, n, 1);
  ReadVec(f, &ep_start_, n, 1);
  if (!f) throw std::runtime_error(fmt::format("replay: '{}' is truncated", path));
}

}  // namespace methods::rl

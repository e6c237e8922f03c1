#include "methods/raps/action.h"

#include <fmt/format.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace methods::raps {
namespace {

void CheckSize(const std::vector<float>& action, const Library& library, const std::vector<int>& enabled) {
  if (static_cast<int>(action.size()) != library.action_dim())
    throw std::invalid_argument(fmt::format("raps: action has {} values, the {} library takes {} (K {} + D {})",
                                            action.size(), library.suite, library.action_dim(),
                                            library.num_primitives(), library.arg_dim));
  if (enabled.empty()) throw std::invalid_argument("raps: no primitive is enabled");
}

}  // namespace

Decoded DecodeAction(const std::vector<float>& action, const Library& library, const std::vector<int>& enabled,
                     double action_scale) {
  CheckSize(action, library, enabled);
  Decoded d;
  for (int i : enabled)
    if (d.primitive < 0 || action[i] > action[d.primitive]) d.primitive = i;
  const int k = library.num_primitives();
  d.args.resize(library.arg_dim);
  for (int j = 0; j < library.arg_dim; ++j) d.args[j] = std::clamp(static_cast<double>(action[k + j]), -1.0, 1.0) * action_scale;
  return d;
}

void Explore(std::vector<float>* action, const Library& library, const std::vector<int>& enabled, double expl_prob,
             double expl_noise, uint64_t seed, int64_t agent_step) {
  CheckSize(*action, library, enabled);
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(agent_step),
                    static_cast<uint32_t>(static_cast<uint64_t>(agent_step) >> 32), 0x72617073u /* "raps" */};
  std::mt19937_64 rng(seq);
  const int k = library.num_primitives();
  if (std::uniform_real_distribution<double>(0, 1)(rng) < expl_prob) {
    const int pick = enabled[std::uniform_int_distribution<size_t>(0, enabled.size() - 1)(rng)];
    for (int i = 0; i < k; ++i) (*action)[i] = i == pick ? 1.0f : -1.0f;
  }
  if (expl_noise <= 0) return;
  std::normal_distribution<double> noise(0, expl_noise);
  for (int j = 0; j < library.arg_dim; ++j)
    (*action)[k + j] = static_cast<float>(std::clamp((*action)[k + j] + noise(rng), -1.0, 1.0));
}

}  // namespace methods::raps

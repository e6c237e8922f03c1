// The flat RAPS action [K scores | D args] in [-1, 1]^(K+D): which primitive it picks, the arguments it hands it,
// and RAPS's exploration of it during training.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "methods/raps/library.h"

namespace methods::raps {

struct Decoded {
  int primitive = -1;    // library index: argmax of the enabled scores (ties: the first)
  Eigen::VectorXd args;  // D values, clipped to [-1, 1] and multiplied by the action scale, m
};

// Throws std::invalid_argument when the action's size is not K + D or `enabled` is empty.
Decoded DecodeAction(const std::vector<float>& action, const Library& library, const std::vector<int>& enabled,
                     double action_scale);

// RAPS exploration of a training action (in place): with probability expl_prob the scores become a one-hot
// (+1 / -1) of a uniformly drawn enabled primitive; every arg gets N(0, expl_noise^2) and is clipped to [-1, 1].
// The draws come from (seed, agent_step) alone, so a resumed cell explores as the uninterrupted one.
void Explore(std::vector<float>* action, const Library& library, const std::vector<int>& enabled, double expl_prob,
             double expl_noise, uint64_t seed, int64_t agent_step);

}  // namespace methods::raps

// Every DrQ-v2 hyperparameter in one struct, declared once as the overridable `rl.*` parameters (config.cc).
// Defaults are DrQ-v2's and the paper's (PSL App. D.3.2; methods/rl/README.md, "Implementation details") except
// hidden_dim: 256 is the CPU default for state observations (about 100 updates/s on one core, against about 6/s
// at the paper's 1024).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/api/param_table.h"
#include "harness/api/params.h"

namespace methods::rl {

// Where the networks run. kAuto: CUDA when the linked libtorch has it, else the CPU.
enum class Device { kAuto, kCpu, kCuda };
inline constexpr harness::EnumName<Device> kDeviceNames[] = {
    {Device::kAuto, "auto"}, {Device::kCpu, "cpu"}, {Device::kCuda, "cuda"}};

struct DrQV2Config {
  int feature_dim = 50;           // trunk output: Linear -> LayerNorm -> tanh
  int hidden_dim = 256;           // actor and critic MLP width (paper: 1024)
  double lr = 1e-4;               // Adam, encoder / actor / critic
  double critic_tau = 0.01;       // Polyak rate of the target critic
  std::string stddev_schedule = "linear(1.0,0.1,500000)";  // exploration std, agent steps
  double stddev_clip = 0.3;       // noise clip inside the updates
  double actor_preact_reg = 0.0;  // weight of E[sum_i u_i^2] (u: the actor's pre-tanh mean) in the actor loss
  int actor_update_every = 1;     // the actor steps on every this many updates (TD3's policy delay: 2)
  // LayerNorm after each hidden layer of the Q heads: not in DrQ-v2; without it RS-Lift collapsed on seeds nobody
  // tuned (methods/rl/README.md, "Learning stability"). false gives DrQ-v2's heads.
  bool critic_layernorm = true;
  int64_t num_expl_steps = 2000;  // agent steps of uniform random actions
  int64_t num_seed_frames = 4000; // env frames before the first update (steps = frames / action_repeat)
  int batch_size = 256;
  int nstep = 3;
  double discount = 0.99;
  int update_every_steps = 2;     // one update every this many agent steps
  int64_t replay_capacity = 750000;  // transitions (PSL: 750K)
  double replay_memory_gb = 4.0;  // cap on replay storage; capacity shrinks to fit (pixels: ~21 KB per frame)
  int augment_pad = 4;            // random shift, replicate pad (pixels only); 0 disables
  int frame_stack = 3;            // pixel frames per network input
  int image_size = 84;            // camera frames are rendered at image_size x image_size
  int threads = 1;                // torch intra-op threads for this worker (1 is fastest for MLPs here)
  Device device = Device::kAuto;
  // Derived, not a parameter: agent steps the whole training takes (train_episodes x agent steps per episode),
  // filled by the trainer; resolves schedules whose durations are shares of the budget. 0: unknown.
  int64_t planned_agent_steps = 0;

  bool operator==(const DrQV2Config&) const = default;
};

// The one declaration of every `rl.*` key: specs and reading both come from it.
const harness::ParamTable<DrQV2Config>& RlParamTable();
// The `rl.*` parameter declarations (defaults above).
std::vector<harness::ParamSpec> RlParamSpecs();
// Reads every `rl.*` key; throws std::logic_error naming a missing key.
DrQV2Config ConfigFromParams(const harness::ParamSet& params);

}  // namespace methods::rl

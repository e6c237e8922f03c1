#include "methods/rl/config.h"

namespace methods::rl {

const harness::ParamTable<DrQV2Config>& RlParamTable() {
  using C = DrQV2Config;
  static const auto table =
      harness::ParamTable<C>("rl.")
          .Int(PSL_FIELD(C, feature_dim), 1, 4096, "trunk feature size (Linear->LayerNorm->tanh)")
          .Int(PSL_FIELD(C, hidden_dim), 1, 8192, "actor/critic MLP width (paper 1024; CPU default 256)")
          .Float(PSL_FIELD(C, lr), 0.0, 1.0, "Adam learning rate of encoder, actor and critic")
          .Float(PSL_FIELD(C, critic_tau), 0.0, 1.0, "Polyak rate of the target critic")
          .String(PSL_FIELD(C, stddev_schedule),
                  "exploration std over agent steps: number | linear(a,b,n) | step_linear(a,b,n,c,m)")
          .Float(PSL_FIELD(C, stddev_clip), 0.0, 10.0, "clip of the policy noise inside updates")
          .Float(PSL_FIELD(C, actor_preact_reg), 0.0, 100.0,
                 "weight of the squared pre-tanh action mean in the actor loss (keeps the tanh off saturation)")
          .Int(PSL_FIELD(C, actor_update_every), 1, 100, "the actor steps on every this many updates (TD3: 2)")
          .Bool(PSL_FIELD(C, critic_layernorm), "LayerNorm after each hidden layer of the Q heads (false: DrQ-v2's heads)")
          .Int(PSL_FIELD(C, num_expl_steps), 0, 1e12, "agent steps of uniform random actions")
          .Int(PSL_FIELD(C, num_seed_frames), 0, 1e12, "env frames before the first update")
          .Int(PSL_FIELD(C, batch_size), 1, 65536, "transitions per update")
          .Int(PSL_FIELD(C, nstep), 1, 100, "n of the n-step return")
          .Float(PSL_FIELD(C, discount), 0.0, 1.0, "discount gamma per agent step")
          .Int(PSL_FIELD(C, update_every_steps), 1, 1000, "one update every this many agent steps")
          .Int(PSL_FIELD(C, replay_capacity), 1, 1e9, "replay size in transitions (PSL 750K)")
          .Float(PSL_FIELD(C, replay_memory_gb), 0.001, 1024, "memory cap of the replay, GB")
          .Int(PSL_FIELD(C, augment_pad), 0, 32, "random-shift pad in pixels (0: no augmentation)")
          .Int(PSL_FIELD(C, frame_stack), 1, 16, "pixel frames stacked per network input")
          .Int(PSL_FIELD(C, image_size), 16, 512, "camera frame size in pixels (square)")
          .Int(PSL_FIELD(C, threads), 1, 256, "torch intra-op threads of the worker")
          .Enum(PSL_FIELD(C, device), kDeviceNames, "torch device (auto: cuda when available)");
  return table;
}

std::vector<harness::ParamSpec> RlParamSpecs() { return RlParamTable().Specs(); }

DrQV2Config ConfigFromParams(const harness::ParamSet& params) { return RlParamTable().Read(params); }

}  // namespace methods::rl

#include "methods/rl/config.h"

namespace methods::rl {

std::vector<harness::ParamSpec> RlParamSpecs() {
  using namespace harness;
  const DrQV2Config d;
  return {
      IntParam("rl.feature_dim", d.feature_dim, 1, 4096, "trunk feature size (Linear->LayerNorm->tanh)"),
      IntParam("rl.hidden_dim", d.hidden_dim, 1, 8192, "actor/critic MLP width (paper 1024; CPU default 256)"),
      FloatParam("rl.lr", d.lr, 0.0, 1.0, "Adam learning rate of encoder, actor and critic"),
      FloatParam("rl.critic_tau", d.critic_tau, 0.0, 1.0, "Polyak rate of the target critic"),
      StringParam("rl.stddev_schedule", d.stddev_schedule,
                  "exploration std over agent steps: number | linear(a,b,n) | step_linear(a,b,n,c,m)"),
      FloatParam("rl.stddev_clip", d.stddev_clip, 0.0, 10.0, "clip of the policy noise inside updates"),
      IntParam("rl.num_expl_steps", d.num_expl_steps, 0, 1e12, "agent steps of uniform random actions"),
      IntParam("rl.num_seed_frames", d.num_seed_frames, 0, 1e12, "env frames before the first update"),
      IntParam("rl.batch_size", d.batch_size, 1, 65536, "transitions per update"),
      IntParam("rl.nstep", d.nstep, 1, 100, "n of the n-step return"),
      FloatParam("rl.discount", d.discount, 0.0, 1.0, "discount gamma per agent step"),
      IntParam("rl.update_every_steps", d.update_every_steps, 1, 1000, "one update every this many agent steps"),
      IntParam("rl.replay_capacity", d.replay_capacity, 1, 1e9, "replay size in transitions (PSL 750K)"),
      FloatParam("rl.replay_memory_gb", d.replay_memory_gb, 0.001, 1024, "memory cap of the replay, GB"),
      IntParam("rl.augment_pad", d.augment_pad, 0, 32, "random-shift pad in pixels (0: no augmentation)"),
      IntParam("rl.frame_stack", d.frame_stack, 1, 16, "pixel frames stacked per network input"),
      IntParam("rl.image_size", d.image_size, 16, 512, "camera frame size in pixels (square)"),
      IntParam("rl.threads", d.threads, 1, 256, "torch intra-op threads of the worker"),
      ChoiceParam("rl.device", d.device, {"auto", "cpu", "cuda"}, "torch device (auto: cuda when available)"),
  };
}

DrQV2Config ConfigFromParams(const harness::ParamSet& p) {
  DrQV2Config c;
  c.feature_dim = static_cast<int>(p.GetInt("rl.feature_dim"));
  c.hidden_dim = static_cast<int>(p.GetInt("rl.hidden_dim"));
  c.lr = p.GetFloat("rl.lr");
  c.critic_tau = p.GetFloat("rl.critic_tau");
  c.stddev_schedule = p.GetString("rl.stddev_schedule");
  c.stddev_clip = p.GetFloat("rl.stddev_clip");
  c.num_expl_steps = p.GetInt("rl.num_expl_steps");
  c.num_seed_frames = p.GetInt("rl.num_seed_frames");
  c.batch_size = static_cast<int>(p.GetInt("rl.batch_size"));
  c.nstep = static_cast<int>(p.GetInt("rl.nstep"));
  c.discount = p.GetFloat("rl.discount");
  c.update_every_steps = static_cast<int>(p.GetInt("rl.update_every_steps"));
  c.replay_capacity = p.GetInt("rl.replay_capacity");
  c.replay_memory_gb = p.GetFloat("rl.replay_memory_gb");
  c.augment_pad = static_cast<int>(p.GetInt("rl.augment_pad"));
  c.frame_stack = static_cast<int>(p.GetInt("rl.frame_stack"));
  c.image_size = static_cast<int>(p.GetInt("rl.image_size"));
  c.threads = static_cast<int>(p.GetInt("rl.threads"));
  c.device = p.GetString("rl.device");
  return c;
}

}  // namespace methods::rl

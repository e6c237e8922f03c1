# The learning-stability study of issue 13 (methods/rl/README.md, "Learning stability"): psl on RS-Lift in the CPU
# learner setting, one change per arm against DrQ-v2's plain heads, seeds 3-4 (where the committed setting had
# collapsed) and 20-22 (fresh), 2400 episodes of the quick schedule (std 1.0 -> 0.1 over 50K agent steps, what
# `50%` gives a 4000-episode quick cell), evaluation every 200 episodes.
# Arms: base (DrQ-v2's Q heads), critic LayerNorm (the learner's default since), gamma 0.98 (the official code's
# effective discount), a pre-tanh penalty 1e-3 on the actor mean (the saturation hypothesis), TD3's policy delay.
# Run: psl-harness run experiments/learn_stability.yaml --jobs 2   (~25 min per cell on one core)
name: learn_stability
description: "RS-Lift collapse study: base vs critic LayerNorm vs gamma 0.98 vs pre-tanh penalty vs actor delay"
budget: quick
grid:
  method: [psl]
  task: [RS-Lift]
  seed: [3, 4, 20, 21, 22]
zip:
  rl.critic_layernorm: [false, true, false, false, false]
  rl.discount: [0.99, 0.99, 0.98, 0.99, 0.99]
  rl.actor_preact_reg: [0.0, 0.0, 0.0, 0.001, 0.0]
  rl.actor_update_every: [1, 1, 1, 1, 2]
fixed:
  train_episodes: 2400
  rl.stddev_schedule: "linear(1.0,0.1,50000)"
methods:
  psl: {psl.obs: state_local, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

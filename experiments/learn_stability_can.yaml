# The two-stage half of the issue-13 study (methods/rl/README.md, "Learning stability"): psl on RS-Can with the
# critic LayerNorm heads (the learner's default), fresh seeds 20-21, 2400 episodes of a quick RS-Can cell's schedule
# (std 1.0 -> 0.1 over 100K agent steps, what `50%` gives its 4000 episodes of 49 agent steps).
# Run: psl-harness run experiments/learn_stability_can.yaml --jobs 2   (~45 min per cell on one core)
name: learn_stability_can
description: "issue-13 study, two-stage half: psl RS-Can with critic LayerNorm, fresh seeds, 2400 episodes"
budget: quick
grid:
  method: [psl]
  task: [RS-Can]
  seed: [20, 21]
fixed:
  train_episodes: 2400
  rl.critic_layernorm: true
methods:
  psl: {psl.obs: state_local, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false, rl.stddev_schedule: "linear(1.0,0.1,100000)"}

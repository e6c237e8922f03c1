# Fig. C.1 of the paper: camera view ablation for PSL on RS-Can. The learner observes the wrist camera, the
# fixed camera, or both (the paper's setting, 84x84 RGB), or their state analogues (local: the target pose in
# the end-effector frame + proprioception; global: object poses in the world frame), which run on a 2-core
# machine. The paper reports learning curves (wrist reaches ~100% 4x faster than fixed, 3x faster than
# wrist+fixed), so `psl-harness plot` draws curves per view; Table C.1 (chaining pre-trained policies on
# Kitchen) appears in the table as "not run". Reproduce with `make reproduce-camera`.
name: camera_ablation
description: "Fig. C.1: PSL camera view (wrist / fixed / wrist+fixed and state analogues) on RS-Can"
budget: quick
grid:
  method: [psl]
  task: [RS-Can]
  seed: budget
  psl.obs: [wrist, fixed, wrist+fixed, state_local, state_global]
# The observation varies; everything else is the CPU learner setting of experiments/learn_rs.yaml
# (methods/rl/README.md, "The CPU learner setting"): oracle target poses, teleport between stages and no motion
# planning (the official code's training setup: methods/psl/README.md, "What the official code does"), and DrQ-v2's
# "easy" exploration schedule (std 1.0 -> 0.1 over the first half of the cell's agent steps, `50%`;
# methods/rl/README.md "Learning stability"). Measured with `psl-harness bench seq`: the full Seq pipeline (motion planning against the
# point-cloud checker at every stage transition) adds ~0.3 CPU s per 4-stage episode, ~10 min per 2000-episode
# cell (methods/seq/README.md, "Cost").
# For the paper budget on a GPU, use the paper's settings instead: delete these overrides and the `fixed:`
# schedule (medium: linear(1.0,0.1,500000)).
methods:
  psl: {seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"

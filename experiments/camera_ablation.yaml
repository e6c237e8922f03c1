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

# Table 3 of the paper: noisy pose ablation on RS-Can. Zero-mean Gaussian noise with std sigma (m) is added to
# the estimated target position; SayCan (open loop) and PSL (learns online) are evaluated at each sigma.
# Reproduce with `make reproduce-table3` or `psl-harness run experiments/noise_ablation.yaml`, then
# `psl-harness table experiments/noise_ablation.yaml` (sigma as columns, paper numbers beside ours).
#
# The paper's rows: SayCan (saycan), PSL (psl). Rows whose method is not registered yet show as "not run".
name: noise_ablation
description: "Table 3: pose-estimate noise sigma (m) on RS-Can, SayCan vs PSL"
budget: quick
grid:
  method: [psl, saycan]
  task: [RS-Can]
  seed: budget
  seq.pose_noise_sigma: [0, 0.01, 0.025, 0.1, 0.5]
# Learners run the CPU learner setting of experiments/learn_rs.yaml (methods/rl/README.md, "The CPU learner setting"):
# psl with state_local+object observations, oracle target poses, teleport between stages and no motion planning (the official
# code's training setup: methods/psl/README.md, "What the official code does"), and DrQ-v2's "easy" exploration
# schedule (std 1.0 -> 0.1 over the first half of the cell's agent steps, `50%`; methods/rl/README.md "Learning
# stability"). Measured with `psl-harness bench seq`: the full Seq pipeline (motion planning against the
# point-cloud checker at every stage transition) adds ~0.3 CPU s per 4-stage episode, ~10 min per 2000-episode
# cell (methods/seq/README.md, "Cost").
# psl.obs state_local+object (since 2026-12-25; state_local before): the stage object's position is observed, as the
# paper's wrist camera sees it; why and what it changed: methods/psl/LEARN.md item 2 (experiments/rs_psl_obs.yaml).
# Under pose noise, +object still gives the simulator's object position, at any distance; the paper's wrist camera
# sees the object only while it is in view, so at large sigma our psl knows more than the paper's.
# For the paper budget on a GPU, use the paper's settings instead: delete these overrides and the `fixed:`
# schedule (medium: linear(1.0,0.1,500000)) and set psl.obs: wrist.
methods:
  psl: {psl.obs: state_local+object, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"

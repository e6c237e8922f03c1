# Sec. 5.2 of the paper: stage termination conditions vs a plain 25-step timeout on RS-Can ("after 10K
# episodes ... 100% vs. 69%"). `condition` ends a stage when its termination condition holds (or after 25
# steps); `timeout` ends every stage after 25 steps. Reproduce with `make reproduce-timeout`.
name: timeout_ablation
description: "Sec. 5.2: PSL stage termination by condition vs 25-step timeout on RS-Can"
budget: quick
grid:
  method: [psl]
  task: [RS-Can]
  seed: budget
  psl.stage_termination: [condition, timeout]
# The CPU learner setting of experiments/learn_rs.yaml (state_local, oracle poses, teleport, no motion planning, the
# "easy" exploration schedule; methods/rl/README.md, "The CPU learner setting"), so the `condition` cells are the very
# cells of learn_rs's psl RS-Can row: one run fills both grids.
methods:
  psl: {psl.obs: state_local, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"

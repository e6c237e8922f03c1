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

# Learning check (issues 5 and 13): PSL with the CPU learner setting (state_local observations, oracle poses,
# teleport between stages, no motion planning: the official training setup) and the E2E baseline (state_global,
# 500 env steps per episode, action repeat 2: the official E2E setting) on a one-stage and a two-stage robosuite
# task, at the quick budget, 5 seeds.
# Target (issue 13): psl final (mean of the last 3 evaluation points) >= 0.9 on RS-Lift and RS-Can on at least 4
# of 5 seeds, and no seed that, after first reaching 0.9, stays below 0.5 for more than 2 evaluation points.
# One setting for both tasks: DrQ-v2's "easy" schedule (std 1.0 -> 0.1) over the first half of the cell's agent
# steps (`50%`: 48K agent steps for RS-Lift's 24-step episodes, 98K for RS-Can's 49), and the critic's Q heads
# with LayerNorm (the learner's default since issue 13). Why: methods/rl/README.md, "Learning stability".
# Run: psl-harness run experiments/learn_rs.yaml --jobs 2
name: learn_rs
description: "psl (state_local, oracle, teleport) and e2e (state_global) on RS-Lift and RS-Can, quick budget"
budget: quick
grid:
  method: [psl, e2e]
  task: [RS-Lift, RS-Can]
  seed: [0, 1, 2, 3, 4]
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
methods:
  psl: {psl.obs: state_local, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

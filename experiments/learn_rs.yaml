# Learning-module check (issue 5): PSL with the CPU learner setting (state_local observations, oracle poses,
# teleport between stages, no motion planning: the official training setup, psl_official_code.md §3.1) and the
# E2E baseline (state_global) on a one-stage and a two-stage robosuite task, at the quick budget.
# Target: psl >= 90% final eval success on RS-Lift and RS-Can on at least 2 of 3 seeds.
# Exploration: DrQ-v2's "easy" schedule (std 1.0 -> 0.1 over 100K agent steps) instead of the paper's "medium"
# (500K): a quick cell has ~100-200K agent steps, so under "medium" the training std stays near 0.8-1.0 and the
# deterministic eval policy of psl RS-Lift swung between 100% and 0% (seed 1: 1.0 at 500 episodes, 0.0 at 800);
# with "easy" it stayed at 90-100% from episode 400 to 800 (README section "rl").
# Run: psl-harness run experiments/learn_rs.yaml --jobs 1   (results: README section "rl").
name: learn_rs
description: "psl (state_local, oracle, teleport) and e2e (state_global) on RS-Lift and RS-Can, quick budget"
budget: quick
grid:
  method: [psl, e2e]
  task: [RS-Lift, RS-Can]
  seed: budget
methods:
  psl: {psl.obs: state_local, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,100000)"

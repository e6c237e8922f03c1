# Learning-module check (issue 5): PSL with the CPU learner setting (state_local observations, oracle poses,
# teleport between stages, no motion planning: the official training setup, psl_official_code.md §3.1) and the
# E2E baseline (state_global) on a one-stage and a two-stage robosuite task, at the quick budget.
# Target: psl >= 90% final eval success on RS-Lift and RS-Can on at least 2 of 3 seeds.
# Exploration: DrQ-v2's "easy" schedule (std 1.0 -> 0.1) instead of the paper's "medium" (500K agent steps): a
# quick cell has only ~100-200K agent steps, so under "medium" the training std stays near 0.8-1.0 and the
# deterministic eval policy swung between 100% and 0%. The schedule counts agent steps, and an RS-Lift episode is
# half as long as an RS-Can one (24 vs 49 agent steps), so each task gets a length that brings the std to 0.1
# about halfway through its 4000 episodes: 50K steps for RS-Lift, 100K for RS-Can. With 100K on RS-Lift the std
# was still ~0.15 at the end and seed 1 collapsed to 0.2 (README section "rl").
# Run: psl-harness run experiments/learn_rs.yaml --jobs 1   (results: README section "rl").
name: learn_rs
description: "psl (state_local, oracle, teleport) and e2e (state_global) on RS-Lift and RS-Can, quick budget"
budget: quick
grid:
  method: [psl, e2e]
  seed: budget
zip:
  task: [RS-Lift, RS-Can]
  rl.stddev_schedule: ["linear(1.0,0.1,50000)", "linear(1.0,0.1,100000)"]
methods:
  psl: {psl.obs: state_local, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

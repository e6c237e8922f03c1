# Table 2 of the paper: multi-stage (long-horizon) tasks, success rate at convergence. Reproduce with
# `make reproduce-table2` (BUDGET=quick by default).
#
# The paper's rows: E2E (e2e), RAPS (raps), TAMP (tamp), SayCan (saycan), PSL (psl); its columns add the
# Kitchen tasks K-MS-3/5/7/10, which this project does not build yet. This grid lists the registered methods
# and tasks (`psl-harness list methods|tasks`); `psl-harness table` shows the rest as "not run" beside the
# paper's numbers (results/paper/table2.csv). Add a method here when it lands.
name: table2
description: "Table 2: multi-stage tasks (RS-CerealMilk, RS-CanBread, RS-NutAssembly; 4 stages each)"
budget: quick
# The quick preset's 4000 episodes would make this grid ~4.5 h on 2 idle cores (psl costs ~0.29 CPU-s per
# 50-step episode, these tasks have 100); 2000 keeps `make reproduce-table2` near the 3 hours it is meant to
# take. `--budget paper` (any --budget but quick) replaces this override with the preset's own numbers.
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  train_episodes: 2000
grid:
  method: [e2e, psl, saycan, scripted, tamp, raps]
  task: [RS-CerealMilk, RS-CanBread, RS-NutAssembly]
  seed: budget
# Learners run the CPU learner setting of experiments/learn_rs.yaml (methods/rl/README.md, "The CPU learner setting"):
# psl with state_local+object observations, oracle target poses, teleport between stages and no motion planning (the official
# code's training setup: methods/psl/README.md, "What the official code does"), and DrQ-v2's "easy" exploration
# schedule (std 1.0 -> 0.1 over the first half of the cell's agent steps, `50%`; methods/rl/README.md "Learning
# stability"). Measured with `psl-harness bench seq`: the full Seq pipeline (motion planning against the
# point-cloud checker at every stage transition) adds ~0.3 CPU s per 4-stage episode, ~10 min per 2000-episode
# cell (methods/seq/README.md, "Cost").
# psl.obs state_local+object (since 2026-12-25; state_local before): the stage object's position is observed, as the
# paper's wrist camera sees it; why and what it changed: methods/psl/LEARN.md item 2 (experiments/rs_psl_obs.yaml).
# For the paper budget on a GPU, use the paper's settings instead: delete these overrides and the `fixed:`
# schedule (medium: linear(1.0,0.1,500000)) and set psl.obs: wrist.
# TAMP is stochastic (samplers, planner): the paper averages it over 50 evaluations (App. E.3).
# raps: RL over the RAPS robosuite primitives with DrQ-v2 on state_global (raps.learner drqv2), not the paper's
# DreamerV2 on the fixed camera; horizon 5 primitives for one-stage tasks, 15 for multi-stage (methods/raps/README.md).
methods:
  psl: {psl.obs: state_local+object, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}
  tamp: {eval_episodes: 50}
  # The oracle needs more time than PSL's horizon (methods/scripted/README.md): at 4x it is the reference row.
  scripted: {scripted.horizon_scale: 4}
  # e2e's 500-step episodes cost ~3.5x a psl episode (experiments/README.md, "Reproducing the paper's tables and
  # figures"): at 1000 of them it gets 250K agent steps, about psl's 200K (2000 episodes of 100), and the grid
  # stays near 3 h on 2 cores.
  e2e: {train_episodes: 1000}

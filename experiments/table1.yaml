# Table 1 of the paper: Robosuite two-stage tasks, success rate after training (learners) or of the plan
# (planners), per method and task. Reproduce with `make reproduce-table1` (BUDGET=quick by default).
#
# The paper's rows: E2E (e2e), RAPS (raps), TAMP (tamp), SayCan (saycan), PSL (psl). This grid lists the ones
# registered in this build (`psl-harness list methods`); `psl-harness table` shows the others as "not run"
# beside their paper numbers (results/paper/table1.csv). Add a method here when it lands.
name: table1
description: "Table 1: Robosuite two-stage tasks (PickPlace Bread/Can/Milk/Cereal, NutAssembly Round/Square)"
budget: quick
grid:
  method: [e2e, psl, saycan, scripted, tamp, raps]
  task: [RS-Bread, RS-Can, RS-Milk, RS-Cereal, RS-NutRound, RS-NutSquare]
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
# seq.place held (since 2026-12-25; fixed, the official rule, before): a place pre-pose puts the held object, not the
# hand, over the target. On the nut tasks the fixed rule left the ring 7-9 cm from its peg after a learned grasp and
# RS-NutAssembly's places met their condition in 0-6% of stages over its last ~600 episodes; with held 13-64%, and
# seeds 0-2 ended at 0.03, 0.20, 0.03 against 0.00 (methods/seq/README.md, "Place targets";
# experiments/rs_psl_place.yaml). On the bins it moves the object by a learned grasp's offset, 1-2 cm.
methods:
  psl: {psl.obs: state_local+object, seq.place: held, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}
  tamp: {eval_episodes: 50}
  # The oracle needs more time than PSL's horizon (methods/scripted/README.md): at 4x it is the reference row.
  scripted: {scripted.horizon_scale: 4}
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"

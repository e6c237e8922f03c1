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
  method: [e2e, psl, saycan, scripted, tamp]
  task: [RS-Bread, RS-Can, RS-Milk, RS-Cereal, RS-NutRound, RS-NutSquare]
  seed: budget
# TAMP is stochastic (samplers, planner): the paper averages it over 50 evaluations (App. E.3).
methods:
  tamp: {eval_episodes: 50}

# Issue 3 check: the privileged-state scripted oracle (methods/scripted) on all 11 robosuite tasks, 50 evaluation
# episodes (50 seeds, the shared protocol's held-out eval seeds) per task, at PSL's horizon (scale 1) and at 4x it
# (robosuite itself allows 1000 steps). Target: >= 95% success at the scale the oracle needs (results:
# methods/scripted/README.md).
# Run: psl-harness run experiments/oracle.yaml --db results/oracle.db   (about 10 min on 2 cores)
name: oracle
description: "scripted oracle on the 11 RS tasks, 50 eval episodes each, horizon x1 and x4"
budget: smoke
grid:
  method: [scripted]
  task: [RS-Lift, RS-Door, RS-Can, RS-Milk, RS-Cereal, RS-Bread, RS-CanBread, RS-CerealMilk, RS-NutRound,
         RS-NutSquare, RS-NutAssembly]
  seed: [0]
  scripted.horizon_scale: [1, 4]
fixed:
  train_episodes: 0
  eval_every: 1
  eval_episodes: 50
  cell_timeout_s: 1800

name: tamp_horizon
description: "tamp diagnostic: how many failures are the horizon (PSL horizon x1 vs x2), seed 0, 50 episodes"
budget: quick
grid:
  method: [tamp]
  task: [RS-Bread, RS-Can, RS-Milk, RS-Cereal, RS-NutRound, RS-NutSquare, RS-CerealMilk, RS-CanBread, RS-NutAssembly]
  seed: [0]
  tamp.horizon_scale: [2]
methods:
  tamp: {eval_episodes: 50}

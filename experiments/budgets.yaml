# Budget presets: how much work each cell of a grid does. A grid names one with `budget: quick`;
# `psl-harness run GRID --budget smoke` replaces it (the preset and any budget keys the grid sets).
#
# Budget keys (declared in harness/grid/budgets.cc, one field of methods::Budget each; every preset sets all):
#   train_episodes  int >= 0   training episodes per cell (pure planners ignore it)
#   eval_every      int >= 1   evaluate every this many training episodes
#   eval_episodes   int >= 1   episodes per evaluation point
#   seeds           int 1-1000 seeds 0..seeds-1 per (method, task, ...) when a grid says `seed: budget`
#                              or sets no seed at all
#   cell_timeout_s  float >= 0 wall-clock limit per cell attempt in seconds; 0 = none
# A grid may refine any key for all its cells under `fixed:` (e.g. `train_episodes: 500`) or for one method
# under `methods: {tamp: {eval_episodes: 50}}`. Every budget value is part of the cell config, hence of the
# cell id: changing a preset's numbers makes new cells, it never mixes results of two budgets.
#
# The grid file schema (full example and cell ids: harness/README.md, section "Grids"):
#   name: noise_ablation          # required; results are stored under it
#   description: one line
#   budget: quick                 # a preset below
#   grid:                         # axes; cells = cartesian product, first axis varies slowest
#     method: [psl, saycan]
#     task: [RS-Can]
#     seed: budget                # or [0, 1, 2], or {count: 3, start: 0}; omitted = budget
#     seq.pose_noise_sigma: [0, 0.01, 0.025, 0.1, 0.5]   # any declared parameter (psl-harness params METHOD)
#   zip:                          # keys that advance together (one map, or a list of maps), equal lengths
#     psl.obs: [state, rgb_wrist]
#     rl.batch_size: [256, 128]
#   exclude:                      # skip combinations matching every key of one entry (value or list)
#     - {method: saycan, psl.obs: rgb_wrist}
#   fixed:                        # one value for all cells: method, task, seed, parameters, budget keys
#     psl.stage_termination: condition
#   methods:                      # per-method overrides (parameters that method declares, budget keys)
#     saycan: {eval_episodes: 50}
# A dotted key applies to the cells of the methods that declare it and is an error if no method of the grid
# does. Cells that end up identical (same resolved config) are kept once.

smoke:
  doc: CI and `make smoke`; seconds per cell, proves the pipeline runs end to end
  train_episodes: 2
  eval_every: 2
  eval_episodes: 2
  seeds: 1
  cell_timeout_s: 300

quick:
  # Sized by the rl module (methods/rl/README.md, "The CPU learner setting"): a two-stage RS `psl` cell (RS-Can,
  # 50 env steps per episode, state_local, hidden 256, batch 256, one update every 2 steps) costs about 0.29 s of one
  # core per training episode, so 4000 episodes plus 21 evaluation points take about 20 minutes on one core.
  doc: one 2-core machine, state observations; about 20 min per two-stage psl cell on one core
  train_episodes: 4000
  eval_every: 200
  eval_episodes: 10
  seeds: 3
  cell_timeout_s: 7200

paper:
  # Sec. 4: "Each method is trained for 10K episodes total ... we run 7 seeds on every task and average
  # across 10 evaluations". App. E.3 averages TAMP over 50 evaluations: set `methods: {tamp: {eval_episodes: 50}}`
  # in grids that run it. The paper gives no evaluation interval; 250 episodes gives 40 curve points.
  # Observations (84x84 wrist RGB, App. D.3.2) are method parameters, set in the grids.
  doc: the paper's protocol (10K episodes, 7 seeds); needs GPUs or a cluster
  train_episodes: 10000
  eval_every: 250
  eval_episodes: 10
  seeds: 7
  cell_timeout_s: 0

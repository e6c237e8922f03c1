# Table C.2 of the paper: the two-stage Meta-World tasks (MW-BinPick, MW-Assembly, MW-Hammer), success rate after
# 10K training episodes; `psl-harness table experiments/tableC2.yaml` shows ours beside results/paper/tableC2.csv.
#
# The paper's rows: E2E (e2e), RAPS (raps), TAMP (tamp), SayCan (saycan), PSL (psl). This grid lists the methods
# that run on the Sawyer today (envs/metaworld/README.md, "Methods"); scripted is our oracle reference row. tamp has
# no MW-Hammer problem (a tool push): its Hammer cells record fail.no_problem for every episode (success 0; the
# paper's TAMP also reads 0.0 there).
# raps: RL over RAPS's Meta-World primitives with DrQ-v2 on state_global (raps.learner drqv2), not the paper's
# DreamerV2 on the camera; horizon 15 primitives for these two-stage tasks (methods/raps/README.md).
name: tableC2
description: "Table C.2: two-stage Meta-World tasks (MW-BinPick, MW-Assembly, MW-Hammer)"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
grid:
  method: [e2e, psl, saycan, scripted, tamp, raps]
  task: [MW-BinPick, MW-Assembly, MW-Hammer]
  seed: budget
# psl's place pre-pose: the official fixed one (the paper's row), and on MW-Assembly also the one from the held
# wrench, 2 cm lower (its own row; the same cells as experiments/mw_psl_place.yaml). saycan declares the keys too.
zip:
  seq.place: [fixed, held]
  seq.place_dz: [0.0, -0.02]
exclude:
  - {method: saycan, seq.place: held}
  - {seq.place: held, task: [MW-BinPick, MW-Hammer]}
# PSL runs Meta-World with action repeat 2 (200 env steps, 100 decisions; e2e's default is already 2). The
# learners use the CPU setting of experiments/table2.yaml: oracle target poses, teleport between stages and no
# motion planning (the official code's training setup). psl observes state_local+object, state_local plus where the
# stage's object is in the hand's frame. Over seeds 0-8 it reached 0.8 on 11 of 13 BinPick and Assembly cells,
# state_local on 6 of 12; both fail some Assembly seeds (+object: seeds 0 and 2 of this table), holding the wrench
# beside the peg. The paper's row keeps the official fixed place pre-pose; the row with a pre-pose from the held
# wrench, 2 cm lower, removes that failure (envs/metaworld/README.md, "The place pre-pose"). e2e keeps its
# 500-step horizon default (the official E2E episode length; e2e.horizon 0 would be PSL's 200).
# psl's stage timeout is 50 env steps here, 25 decisions at action repeat 2 (PSL's H_l of 25): at the default 25 env
# steps a grasp had 12 decisions and psl learned BinPick on 1 of 3 seeds (experiments/mw_stage_timeout.yaml,
# envs/metaworld/README.md "Table C.2 at quick").
# TAMP is stochastic (samplers, planner): the paper averages it over 50 evaluations (App. E.3).
methods:
  psl: {psl.obs: state_local+object, psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport,
        seq.motion_plan: false, seq.stage_timeout: 50}
  tamp: {eval_episodes: 50}

# psl on Meta-World with the stage timeout counted in decisions instead of env steps (envs/metaworld/README.md,
# "Table C.2 at quick"): PSL's H_l is 25, and at Meta-World's action repeat 2 the default seq.stage_timeout of 25
# env steps leaves a grasp 12 decisions, where a close-and-lift script needs about 7. The 25 arm is tableC2's psl
# cells (same config, same ids); the 50 arm gives each stage 25 decisions.
name: mw_stage_timeout
description: "psl on MW-BinPick and MW-Assembly: seq.stage_timeout 25 vs 50 env steps (12 vs 25 decisions)"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
grid:
  method: [psl]
  task: [MW-BinPick, MW-Assembly]
  seed: budget
  seq.stage_timeout: [25, 50]
methods:
  psl: {psl.obs: state_local, psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

# psl on Meta-World with state_local vs state_local+object (methods/psl/LEARN.md): does showing the learner where the
# stage's object is (in the hand, beside a clamped pre-pose) make the result hold across seeds? state_local failed
# on fresh seeds (envs/metaworld/README.md, "Fresh seeds"). The state_local cells are those of tableC2.yaml (seeds
# 0-2) and mw_psl_confirm.yaml (seeds 3-5): same configs, same ids.
name: mw_psl_obs
description: "psl on MW-BinPick and MW-Assembly: psl.obs state_local vs state_local+object, stage timeout 50, seeds 0-5"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  seq.stage_timeout: 50
grid:
  method: [psl]
  psl.obs: [state_local, state_local+object]
  seed: [0, 1, 2, 3, 4, 5]
  task: [MW-Assembly, MW-BinPick]
methods:
  psl: {psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

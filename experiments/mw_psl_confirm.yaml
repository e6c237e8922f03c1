# Fresh-seed check of psl on Meta-World at seq.stage_timeout 50 (envs/metaworld/README.md, "Table C.2 at quick").
# The 50 was chosen on seeds 0-2 (experiments/mw_stage_timeout.yaml); these seeds were never looked at before the
# choice, so they say whether the result holds on seeds nobody tuned on.
name: mw_psl_confirm
description: "psl on MW-BinPick and MW-Assembly at seq.stage_timeout 50 on fresh seeds 3-5"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  seq.stage_timeout: 50
grid:
  method: [psl]
  seed: [3, 4, 5]
  task: [MW-Assembly, MW-BinPick]
methods:
  psl: {psl.obs: state_local, psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

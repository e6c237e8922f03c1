# rs_psl_obs's state_local+object arm on fresh seeds 3-5: the check of a choice made on seeds 0-2 (no psl cell had run
# on these seeds of RS-CerealMilk before the choice).
name: rs_psl_obs_fresh
description: "psl on RS-CerealMilk with psl.obs state_local+object, table2's setting, fresh seeds 3-5"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  train_episodes: 2000
  psl.obs: state_local+object
grid:
  method: [psl]
  task: [RS-CerealMilk]
  seed: [3, 4, 5]
methods:
  psl: {seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

# Fresh-seed check of psl.obs state_local+object on Meta-World (envs/metaworld/README.md, "state_local+object on the
# seeds that failed"). +object was chosen after looking at seeds 3 and 4, where state_local failed; seeds 6-8 were
# never run with any psl setting before that choice, so they say whether it holds on seeds nobody tuned on. The
# config is mw_psl_obs.yaml's +object arm, only the seeds differ.
name: mw_psl_obs_fresh
description: "psl on MW-BinPick and MW-Assembly with psl.obs state_local+object, stage timeout 50, fresh seeds 6-8"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  seq.stage_timeout: 50
grid:
  method: [psl]
  seed: [6, 7, 8]
  task: [MW-Assembly, MW-BinPick]
methods:
  psl: {psl.obs: state_local+object, psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport,
        seq.motion_plan: false}

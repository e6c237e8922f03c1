# Fresh-seed check of mw_psl_place.yaml's lowered held arm (seq.place held, seq.place_dz -0.02) on MW-Assembly.
# The arm was made after looking at seeds 0, 2 and 6; seeds 9-11 had never run with any psl setting before.
name: mw_psl_place_fresh
description: "psl on MW-Assembly, state_local+object, place pre-pose from the held object and 2 cm lower, fresh seeds 9-11"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  seq.stage_timeout: 50
  seq.place: held
  seq.place_dz: -0.02
grid:
  method: [psl]
  seed: [9, 10, 11]
  task: [MW-Assembly]
methods:
  psl: {psl.obs: state_local+object, psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport,
        seq.motion_plan: false}

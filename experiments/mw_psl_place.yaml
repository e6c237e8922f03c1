# Where the place pre-pose puts the hand (methods/seq/README.md, "Place targets"). With seq.place fixed (the
# official code) the pre-pose is a fixed offset from the peg, right for the scripted grasp only: a learned grasp
# left MW-Assembly's ring 2.6-3.3 cm off the peg's axis on average, more than its ~1 cm of clearance, and seeds 0
# and 2 settled for holding it there. seq.place held takes the offset's xy from where the held object sits in the
# hand. The fixed arm is mw_psl_obs.yaml's +object arm (same cells). The third arm also lowers the pre-pose by 2 cm
# (the ring 2 cm instead of 4 cm over the peg top): centred over the peg, Assembly's shaped reward pays 3.1-3.3 per
# step all the way down to the peg top and 10 below it, while a move sideways pays up to 7.6 (methods/seq/README.md).
name: mw_psl_place
description: "psl on MW-Assembly and MW-BinPick, state_local+object, place pre-pose fixed, from the held object, and that 2 cm lower"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  seq.stage_timeout: 50
zip:
  seq.place: [fixed, held, held]
  seq.place_dz: [0.0, 0.0, -0.02]
grid:
  method: [psl]
  seed: [0, 1, 2]
  task: [MW-Assembly, MW-BinPick]
exclude:
  - {seq.place: held, task: MW-BinPick}   # BinPick learns with the fixed pre-pose (6 of 6 seeds): not run
methods:
  psl: {psl.obs: state_local+object, psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport,
        seq.motion_plan: false}

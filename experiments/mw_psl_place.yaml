# Where the place pre-pose puts the hand (methods/seq/README.md, "Place targets"). With seq.place fixed (the
# official code) the pre-pose is a fixed offset from the peg, right for the scripted grasp only: a learned grasp
# left MW-Assembly's ring 2.6-3.3 cm off the peg's axis on average, more than its ~1 cm of clearance, and seeds 0
# and 2 settled for holding it there. seq.place held takes the offset's xy from where the held object sits in the
# hand. The fixed arm is mw_psl_obs.yaml's +object arm (same cells).
name: mw_psl_place
description: "psl on MW-Assembly and MW-BinPick, state_local+object, place pre-pose fixed vs from the held object"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  seq.stage_timeout: 50
grid:
  method: [psl]
  seq.place: [fixed, held]
  seed: [0, 1, 2]
  task: [MW-Assembly, MW-BinPick]
methods:
  psl: {psl.obs: state_local+object, psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport,
        seq.motion_plan: false}

# psl on RS-NutAssembly at table2's setting ended at 0.00 on every evaluation point in the timed reproduce-table2
# (seed 0), against the paper's 0.96 ± 0.08. Its nut grasps met their condition in ~66% of stages late in training,
# its places in 3-6% (seq.stageK.condition), and after the place move the held nut's ring sat 7-9 cm from the peg on
# average (seq.stage1/3.held_offset_m; it must be within 3 cm). The fixed place pre-pose (the official peg + [-0.065,
# 0, 0.15]) assumes the scripted grasp, and the move turns the hand from the grasp's yaw back to the reset
# orientation, swinging the ring around it (methods/seq/README.md, "Place targets"). seq.place held puts the ring,
# not the hand, over the peg. The fixed arm's cells are table2.yaml's (same config, same ids).
name: rs_psl_place
description: "psl on RS-NutAssembly: seq.place fixed vs held, table2's setting (2000 episodes)"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  train_episodes: 2000
grid:
  method: [psl]
  seq.place: [fixed, held]
  task: [RS-NutAssembly]
  seed: [0, 1, 2]
methods:
  psl: {psl.obs: state_local+object, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

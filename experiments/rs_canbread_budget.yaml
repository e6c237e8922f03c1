# psl on RS-CanBread at table2's setting (state_local+object, 2000 episodes) ended low in the timed reproduce-table2:
# seeds 0 and 1 at 0.07 and 0.30 against the paper's 0.90 ± 0.20. Their can grasp (seq.stage0.condition, a share of
# the training stages between evaluation points) was still rising at the end: 0.03 -> 0.21 and 0.12 -> 0.60 from
# agent step 96K to 192K, where RS-CerealMilk's cereal grasp passed 0.9 by step 96K. Is it the budget? This grid
# trains the same cells twice as long, the quick preset's 4000 episodes (table1's), with the same relative exploration
# schedule (std 1.0 -> 0.1 over the first half of the cell's agent steps).
name: rs_canbread_budget
description: "psl on RS-CanBread: table2's setting at 4000 training episodes instead of 2000"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  train_episodes: 4000
grid:
  method: [psl]
  task: [RS-CanBread]
  seed: [0, 1, 2]
methods:
  psl: {psl.obs: state_local+object, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

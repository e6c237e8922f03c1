# RAPS learning check (issue 16): raps with its CPU setting (DrQ-v2 over the flat [scores | args] action on
# state_global; methods/raps/README.md, "Learner") on a one-stage pick (RS-Lift), the door (RS-Door) and a two-stage
# pick-place (RS-Can), at the quick budget, 3 seeds. The RS-Can cells are experiments/table1.yaml's raps cells (same
# config, same ids: one run fills both tables). The multi-stage task of the check is experiments/table2.yaml's
# RS-CanBread at that grid's 2000 episodes (a budget key cannot be a grid axis, so it stays in table2):
#   nice -n 10 psl-harness run experiments/table2.yaml --filter method=raps,task=RS-CanBread --jobs 2
# Cost per cell: methods/raps/README.md, "Measured".
# Run: nice -n 10 psl-harness run experiments/raps_learn.yaml --jobs 2
name: raps_learn
description: "raps (DrQ-v2, state_global) on RS-Lift, RS-Door and RS-Can, quick budget, 3 seeds"
budget: quick
grid:
  method: [raps]
  task: [RS-Lift, RS-Door, RS-Can]
  seed: budget
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"

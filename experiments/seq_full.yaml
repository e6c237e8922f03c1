# The full Sequencing Module as a learning arm (issue 18, item 2): psl with the paper's Seq (vision poses from the
# fixed RGB-D views, AIT* against the point-cloud checker at every stage move, the planned path tracked with joint
# targets) beside the CPU learner setting of the paper grids (oracle poses, teleport, no planning: the official
# code's training setup, methods/psl/README.md "What the official code does"), on a two-stage and a four-stage
# task, quick budget, 3 seeds. The oracle arm's RS-Can cells are experiments/learn_rs.yaml's psl RS-Can seeds 0-2
# (same config, same ids). What the full module costs per episode: methods/seq/README.md, "Cost" (`psl-harness
# bench seq`: ~0.2 CPU s per RS-Can episode, ~0.3 per RS-CanBread episode beyond teleport, i.e. ~15-20 min more
# per 4000-episode cell).
# Run: nice -n 10 psl-harness run experiments/seq_full.yaml --jobs 2
name: seq_full
description: "psl on RS-Can and RS-CanBread: oracle/teleport/no planning vs the paper's full Seq (vision, AIT* on the point cloud, track), quick, 3 seeds"
budget: quick
grid:
  method: [psl]
  task: [RS-Can, RS-CanBread]
  seed: budget
zip:
  seq.pose: [oracle, vision]
  seq.motion_plan: [false, true]
  seq.exec: [teleport, track]
fixed:
  psl.obs: state_local
  rl.stddev_schedule: "linear(1.0,0.1,50%)"

# psl on RS-CerealMilk with state_local vs state_local+object (methods/psl/LEARN.md). At table2's setting, state_local
# ended at 0.10: after agent step 100K of seed 0 the cereal grasp met its condition in 35% of its stages and the milk
# grasp in 11% (metric seq.stageK.condition; a stage also ends on its timeout). state_local shows the learner the stage
# target as Seq estimated it when the stage began, not where the object is once the fingers touch it; the paper's wrist
# camera sees the object. Does adding the object's position in the end-effector frame lift the grasps? The
# state_local cells were table2.yaml's (same config, same ids) until table2 moved to state_local+object on this
# grid's result; its +object cells are now table2's.
name: rs_psl_obs
description: "psl on RS-CerealMilk: psl.obs state_local vs state_local+object, table2's setting (2000 episodes)"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
  train_episodes: 2000
grid:
  method: [psl]
  psl.obs: [state_local, state_local+object]
  task: [RS-CerealMilk]
  seed: [0, 1, 2]
methods:
  psl: {seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}

# Fig. C.2 of the paper: single-stage tasks (plan length 1), success rate against training episodes, per method.
# The paper plots 11 tasks: robosuite Lift and Door, Meta-World Disassemble, Kitchen (5 single-stage tasks) and
# the Obstructed Suite (3). This build has the robosuite and Meta-World ones; Kitchen and Obstructed are not built
# yet (`psl-harness list tasks`), so their curves are missing, not zero. Reproduce with
# `psl-harness run experiments/figC2.yaml` then `psl-harness plot experiments/figC2.yaml` (curves per task).
# Learners run the CPU learner setting of experiments/table1.yaml (psl: state_local+object, oracle poses, teleport, no
# motion planning; e2e and raps: state_global; DrQ-v2's easy schedule over the first half of the cell's agent steps).
# e2e: 500 env steps per episode, action repeat 2 (the official E2E setting); one e2e cell costs about 10x a psl
# cell of the same task (experiments/README.md). raps: the RAPS primitives (robosuite and Meta-World libraries) with DrQ-v2, not the paper's DreamerV2.
name: figC2
description: "Fig. C.2: single-stage tasks (RS-Lift, RS-Door, MW-Disassemble), learning curves"
budget: quick
grid:
  method: [psl, e2e, raps]
  seed: budget
# psl on Meta-World runs tableC2's setting: action repeat 2 (200 env steps, 100 decisions) and a 50-step stage
# timeout (25 decisions, PSL's H_l); robosuite keeps table1's. Both observe the stage object's position (+object).
zip:
  task: [RS-Lift, RS-Door, MW-Disassemble]
  psl.action_repeat: [1, 1, 2]
  seq.stage_timeout: [25, 25, 50]
methods:
  psl: {psl.obs: state_local+object, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false}
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"

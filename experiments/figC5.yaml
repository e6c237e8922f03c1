# Fig. C.5 of the paper: do the baselines gain from the local view? E2E and RAPS with the global view alone (the
# paper's setting for both) against global + local, on RS-Lift, RS-Door, RS-Can and RS-NutRound. The paper's views
# are cameras (fixed, plus wrist); on CPU the state analogs: `state_global` (every object's world pose and the
# proprioception) against `state_global+local` (the same, plus every object's pose in the hand's frame: what the
# wrist camera sees). On a GPU, sweep `e2e.obs: [fixed, fixed+wrist]` and `raps.obs: [fixed, fixed+wrist]` instead.
# The paper found no gain from the local view for either baseline.
# e2e: 500 env steps per episode, action repeat 2; raps: the RAPS primitives with DrQ-v2, not DreamerV2.
name: figC5
description: "Fig. C.5: E2E and RAPS with the global view against global + local (state analogs), four robosuite tasks"
budget: quick
grid:
  method: [e2e, raps]
  task: [RS-Lift, RS-Door, RS-Can, RS-NutRound]
  seed: budget
  e2e.obs: [state_global, state_global+local]
  raps.obs: [state_global, state_global+local]
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"

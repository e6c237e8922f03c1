# CI smoke grid (`make smoke`, part of `make test`): every registered method on a few tasks at the smoke budget,
# so the whole path grid -> cells -> worker processes -> SQLite runs end to end in minutes. `make smoke` runs it
# twice; the second run must start 0 cells (--expect-none). Add each new method's name to `method:`.
name: smoke
description: every registered method on a few robosuite tasks and one Meta-World task at the smoke budget (CI)
budget: smoke
grid:
  method: [e2e, psl, random, saycan, scripted, tamp, raps]
  task: [RS-Lift, RS-Door, RS-Can, MW-BinPick]
  seed: [0]
exclude:
  - {method: tamp, task: RS-Door}   # tamp has no door problem yet (methods/tamp/README.md)
  - {method: raps, task: [RS-Door, RS-Can]}   # one task per raps library (robosuite, Meta-World)

# Table 3 of the paper: noisy pose ablation on RS-Can. Zero-mean Gaussian noise with std sigma (m) is added to
# the estimated target position; SayCan (open loop) and PSL (learns online) are evaluated at each sigma.
# Reproduce with `make reproduce-table3` or `psl-harness run experiments/noise_ablation.yaml`, then
# `psl-harness table experiments/noise_ablation.yaml` (sigma as columns, paper numbers beside ours).
#
# The paper's rows: SayCan (saycan), PSL (psl). Rows whose method is not registered yet show as "not run".
name: noise_ablation
description: "Table 3: pose-estimate noise sigma (m) on RS-Can, SayCan vs PSL"
budget: quick
grid:
  method: [psl, saycan]
  task: [RS-Can]
  seed: budget
  seq.pose_noise_sigma: [0, 0.01, 0.025, 0.1, 0.5]

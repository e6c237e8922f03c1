# Fig. C.4 of the paper (App. C, "Effect of incorrect plans"): PSL trained with an incorrect high-level plan on the
# two-stage Meta-World tasks, beside the correct plan and E2E. The paper plots success against trials and reports
# no numbers ("in some cases, the agent can still learn to solve the task, achieving performance close to E2E"),
# and does not say how its wrong plans were made; ours are three values of psl.plan that corrupt the Plan module's
# plan deterministically (methods/psl/README.md, "Bad plans"):
#   llm           the correct plan (the Plan module's recorded answer; the same cells as experiments/tableC2.yaml)
#   swap_stages   the first two stages trade places  [grasp X, place Y] -> [place Y, grasp X]
#   wrong_object  the first grasp aims at another object of the scene  [grasp X, place Y] -> [grasp Z, place Y]
#   drop_stage    the first stage is left out  [grasp X, place Y] -> [place Y]
# `psl-harness plot` draws one curve per psl.plan value per task, e2e beside them.
name: bad_plans
description: "Fig. C.4: PSL with incorrect plans (swapped stages, wrong object, dropped stage) vs the correct plan and E2E on MW-Assembly, MW-BinPick, MW-Hammer"
budget: quick
fixed:
  rl.stddev_schedule: "linear(1.0,0.1,50%)"
grid:
  method: [e2e, psl]
  task: [MW-Assembly, MW-BinPick, MW-Hammer]
  seed: budget
  psl.plan: [llm, swap_stages, wrong_object, drop_stage]
# psl runs experiments/tableC2.yaml's Meta-World setting (action repeat 2, state_local+object, oracle poses,
# teleport between stages, no motion planning, stage timeout 50 env steps; tableC2.yaml says why), so the
# psl.plan=llm and e2e cells are tableC2's (and the llm cells also experiments/mw_psl_obs.yaml's +object arm).
methods:
  psl: {psl.obs: state_local+object, psl.action_repeat: 2, seq.pose: oracle, seq.exec: teleport,
        seq.motion_plan: false, seq.stage_timeout: 50}

// The `tamp` method: a TAMP-style planner with privileged simulator state (paper App. E.3; methods/tamp/README.md).
// Per episode: the task's symbolic problem (domain.h) gives operator skeletons, the planner (planner.h)
// refines one with samplers and backtracking within a wall-clock budget, and the plan is executed with the
// joint-target controller (Env::StepJointTarget) and the gripper. When a step's outcome differs from its effect
// (grasp missed, object dropped, placement missed) it re-plans from the current state within the same budget.
// Evaluation only (one Evaluate() call); README.md in this folder lists parameters, metrics and results.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "methods/evaluation.h"
#include "methods/method.h"
#include "methods/tamp/planner.h"
#include "methods/tamp/tamp_config.h"

namespace methods {

MethodInfo TampMethod();

namespace tamp {

// What one episode did.
struct TampEpisode {
  EpisodeOutcome outcome;
  std::string failure;          // empty on success; else no_plan, ik, motion_plan, grasp_failed, grasp_slipped,
                                // placement_missed, timeout, sim_error (the first thing that went wrong)
  double plan_time_s = 0;       // planning wall time, all (re)plans, s
  int replans = 0;
  int samples = 0;              // samples tried, all plans
  std::string skeleton;         // the first plan's operators, e.g. "pick(can) place(can,compartment3)"
  std::map<std::string, int> rejects;  // planner sample rejections by where, all plans
  std::string trace;            // env steps per executed segment, e.g. "transit:14 approach:6 close:4 ..."
};

// Runs one episode: Reset(seed), plan, execute (re-planning on a differing outcome), for at most
// ceil(horizon x horizon_scale) env steps; ends early once the task succeeded after the plan's last step.
TampEpisode RunTampEpisode(envs::Env& env, uint64_t seed, const TampConfig& config);

}  // namespace tamp
}  // namespace methods

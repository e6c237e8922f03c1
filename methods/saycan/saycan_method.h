// The `saycan` baseline (paper Sec. 4.2, App. E.4): an LLM plan over the suite's fixed skill library (affordance
// 1 for every skill), the Sequencing Module to each skill's target (same seq.* pose, noise, IK, planning and
// execution modes as psl) and scripted pick/place primitives (saycan_skills.h) instead of a learned policy.
// No learning: one evaluation of eval_episodes episodes. README.md in this folder has details and results.
#pragma once

#include "methods/method.h"

namespace methods {

MethodInfo SayCanMethod();

}  // namespace methods

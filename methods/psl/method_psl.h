// The `psl` method (Plan-Seq-Learn, paper Sec. 3): Plan (LLM plan, psl.plan), Seq (the Sequencer, seq.*) and
// Learn (one DrQ-v2 policy shared by all stages, rl.*; observations psl.obs; stage ends psl.stage_termination),
// trained for budget.train_episodes episodes with the shared evaluation protocol. See methods/psl/LEARN.md.
#pragma once

#include "methods/method.h"

namespace methods {

MethodInfo PslMethod();

}  // namespace methods

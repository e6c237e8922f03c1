// The Meta-World scripts (MW-Assembly, MW-Disassemble, MW-Hammer, MW-BinPick) on privileged state, through the
// Sawyer's 4-D mocap action (1 cm per unit, +1 closes). Each step the mocap is sent toward the phase's hand target
// (the action is 100 x the remaining mocap offset, clipped: the mocap lands on the target when it is within 1 cm);
// phases end on the hand body's actual position. The held object's offset from the hand is re-measured every
// step, so carried objects are aimed by where they are, not where the hand is. Phases and offsets:
// methods/scripted/README.md, "Meta-World".
#pragma once

#include <memory>

#include "methods/scripted/oracle_policy.h"

namespace methods::scripted {

// The script for a Meta-World task (env.task().suite == "metaworld"). Throws std::invalid_argument for another
// MW task name.
std::unique_ptr<OraclePolicy> MakeMetaWorldScript(const envs::Env& env);

}  // namespace methods::scripted

// The Meta-World v2 suite as PSL runs it (numbers: envs/metaworld/README.md): the Sawyer (envs/core/sawyer.h) with
// 4-D mocap control, 200 env steps of 12.5 ms, 50 fixed goals per task. One Task class per family (assembly.cc:
// Assembly and Disassemble; hammer.cc; bin_picking.cc) on the shared base in mw_common.h.
//
// MJCF names a test or an oracle may rely on:
//   Assembly / Disassemble: body "wrench" (free joint "wrench_joint"; sites "wrench_center", "wrench_handle_site"),
//                           mocap body "peg" (site "peg_top")
//   Hammer:     body "hammer" (free joint "hammer_joint"), body "nail" (slide joint "nail_slide"), site "nail_goal"
//   BinPick:    body "cube" (free joint "cube_joint"), bodies "red_bin", "blue_bin"
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "envs/core/task.h"
#include "envs/metaworld/mw_common.h"

namespace envs::metaworld {

// Each takes a fixed goal index 0..49, or kRandomGoal (drawn per episode from the reset seed). A goal index outside
// 0..49 throws std::invalid_argument naming the task.
std::unique_ptr<Task> MakeAssemblyTask(int goal = kRandomGoal);
std::unique_ptr<Task> MakeDisassembleTask(int goal = kRandomGoal);
std::unique_ptr<Task> MakeHammerTask(int goal = kRandomGoal);
std::unique_ptr<Task> MakeBinPickTask(int goal = kRandomGoal);

// The registered Meta-World task names (MW-*), sorted.
std::vector<std::string> MetaWorldTaskNames();
// Builds the named task. Throws std::invalid_argument for an unknown name (naming the MW tasks) or a goal index
// outside 0..49.
std::unique_ptr<Task> MakeMetaWorldTask(const std::string& name, int goal = kRandomGoal);

}  // namespace envs::metaworld

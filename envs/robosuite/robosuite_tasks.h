// The robosuite suite (numbers: envs/robosuite/README.md): one Task class per family (lift.cc, door.cc, pick_place.cc,
// nut_assembly.cc) and the registration table of the 11 PSL tasks (robosuite_tasks.cc).
//
// MJCF names a test or an oracle may rely on:
//   Lift:       body/joint/geom "cube" / "cube_joint" / "cube_geom"
//   Door:       mocap body "door_root", joints "door_hinge" and "door_latch", site "door_handle_site"
//   PickPlace:  bodies "milk", "bread", "cereal", "can" with free joints "<name>_joint"
//   NutAssembly: bodies "square_nut", "round_nut" (joints "<name>_joint", sites "<name>_handle_site"),
//               bodies "gold_peg", "silver_peg"
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "envs/core/task.h"
#include "envs/robosuite/rs_geometry.h"

namespace envs::robosuite {

// RS-Lift: lift the red cube 4 cm above the table.
std::unique_ptr<Task> MakeLiftTask();
// RS-Door: open the latched door past 0.3 rad.
std::unique_ptr<Task> MakeDoorTask();

// One object of a PickPlace task and the compartment its success test wants it in.
struct PickTarget {
  const PickObjectSpec* object;
  int success_bin;  // compartment id 0..3 of the target bin (robosuite's object_to_id)
};
// A PickPlace variant: which objects exist (in robosuite's list order), where each must go, and the text.
struct PickPlaceSpec {
  std::string name;                    // e.g. "RS-Can"
  std::vector<PickTarget> targets;     // objects present, in robosuite's order (Milk, Bread, Cereal, Can)
  bool sample_all_four;                // single-object mode: all 4 are sampled at reset, the others removed
  double reward_scale;                 // PSL's reward_scale: 1 single, 4 multi (cancels robosuite's /4)
  int horizon;                         // env steps (PSL path_length)
  std::string description;             // App. G, verbatim
  std::vector<PlanStep> plan;          // App. G
  // Language label of compartment id 0..3 in this task, chosen so that App. G's text names the success
  // compartment (App. G's bin numbers are not one fixed layout; envs/robosuite/README.md, "Where we chose").
  std::array<std::string, 4> bin_labels;
};
std::unique_ptr<Task> MakePickPlaceTask(const PickPlaceSpec& spec);

// A NutAssembly variant: which nuts exist (0 square -> gold peg, 1 round -> silver peg).
struct NutAssemblySpec {
  std::string name;                    // e.g. "RS-NutRound"
  bool square = true;                  // square (gold) nut present
  bool round = true;                   // round (silver) nut present
  double reward_scale;                 // 1 single, 2 both (cancels robosuite's /2)
  int horizon;
  std::string description;
  std::vector<PlanStep> plan;
};
std::unique_ptr<Task> MakeNutAssemblyTask(const NutAssemblySpec& spec);

// The registered robosuite task names (RS-*), sorted.
std::vector<std::string> RobosuiteTaskNames();
// Builds the named task. Throws std::invalid_argument for an unknown name.
std::unique_ptr<Task> MakeRobosuiteTask(const std::string& name);

}  // namespace envs::robosuite

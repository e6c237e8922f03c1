// RAPS primitive libraries (Dalal et al. 2021; methods/raps/README.md): one table per suite of (name, argument
// slice, low-level routine, step cap). The agent's flat action is [K scores | D args]; the primitive run is the
// argmax of the scores and it reads its own slice of the args. Libraries: robosuite and Meta-World (kitchen: not yet).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace methods::raps {

// What a primitive does with its (scaled) arguments; each runs through the Env API only (executor.h).
enum class Routine {
  kMoveDelta,     // goto ee + args[0:3]
  kTopGrasp,      // goto ee - |args[0]| z with the gripper opening, then close it (robosuite)
  kTopXYGrasp,    // open; goto +y by args[1], then +x by args[0], then +z by args[2] (signed); close (Meta-World)
  kMoveAxis,      // goto ee + max(args[0], 0) * axis (one-sided distance)
  kOpenGripper,   // open for open_steps, arm held
  kCloseGripper,  // close for close_steps, arm held
};

// The gripper command during a primitive's gotos (RAPS's `grasp` flag).
enum class GotoGripper {
  kClosed,  // commanded closed: a held object stays held, an empty hand closes
  kKeep,    // the last gripper command of the episode (Meta-World's move_delta_ee_pose and top_x_y_grasp)
};

struct PrimitiveSpec {
  std::string name;         // e.g. "lift"
  int arg_offset = 0;       // first slot of its arguments in the args part of the action
  int arg_count = 0;        // slots it reads (0: none)
  Routine routine = Routine::kMoveDelta;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // kMoveAxis: unit direction, world frame
  GotoGripper gripper = GotoGripper::kClosed;
};

// Low-level step caps, env steps (robosuite: one env step = 50 ms of simulation; Meta-World: 12.5 ms).
struct StepCaps {
  int goto_steps = 48;   // RAPS robosuite: 100 controller iterations of 12 x 2 ms substeps (control_freq 40) = 2.4 s
  int close_steps = 6;   // RAPS robosuite: 150 substeps of 2 ms = 0.3 s
  int open_steps = 12;   // RAPS robosuite: 300 substeps = 0.6 s
};

// How a goto turns "hand toward target" into the controller's action (executor.cc).
struct GotoCommand {
  // osc_pose: the OSC goal is the target itself, shrunk to the per-step limit (manipulation::PoseAction).
  // mocap_xyz: the mocap moves by gain x (target - ee), at most step_m per env step; the mocap keeps its own pose
  // between steps (Meta-World), so this integrates the error and settles on the target.
  double gain = 1.0;
  double step_m = 0.01;  // mocap_xyz: metres per env step at |a| = 1 (Meta-World's action scale 1/100)
};

// Axis-aligned box the goto targets are clipped to, world frame, m.
struct Workspace {
  Eigen::Vector3d low = Eigen::Vector3d::Zero();
  Eigen::Vector3d high = Eigen::Vector3d::Zero();
};

struct Library {
  std::string suite;                     // TaskInfo::suite it serves, e.g. "robosuite"
  std::string controller;                // RobotInfo::controller its routines drive, e.g. "osc_pose"
  std::vector<PrimitiveSpec> primitives; // K entries; index = score slot
  int arg_dim = 0;                       // D: the args part of the action (max slot used + 1)
  StepCaps caps;
  Workspace workspace;
  GotoCommand command;

  int num_primitives() const { return static_cast<int>(primitives.size()); }
  int action_dim() const { return num_primitives() + arg_dim; }
  // Index of `name`, or -1.
  int Find(std::string_view name) const;
};

// Robosuite (Panda, OSC_POSE): K = 10, D = 10.
const Library& RobosuiteLibrary();
// Meta-World (Sawyer, mocap_xyz, fingers always down): K = 10, D = 12.
const Library& MetaWorldLibrary();
// The library for a suite, or nullptr when there is none yet.
const Library* LibraryForSuite(const std::string& suite);
// Suites that have a library, for messages.
std::vector<std::string> LibrarySuites();

// The primitives a cell enables, from `raps.primitives`: "all", or a comma-separated list of entries `name` or
// `name:N` (N: the argument count the grid expects; it must be the library's). Returns the enabled indices in
// library order, or the first problem found ("unknown primitive 'x'; valid: ...", "lift takes 1 argument, not 2").
struct PrimitiveSelection {
  std::vector<int> enabled;  // library indices
  std::string error;         // empty when the text fits the library
};
PrimitiveSelection ParsePrimitiveSelection(const std::string& text, const Library& library);

}  // namespace methods::raps

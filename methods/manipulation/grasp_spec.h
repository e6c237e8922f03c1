// How to pick each robosuite (and Meta-World) object with the parallel-jaw gripper from above: grip height, the object's top and
// footprint, which way the closing axis may lie, carry and release heights. Privileged geometry of our stand-ins
// for robosuite's objects (envs/robosuite); the scripted oracle and tamp's grasp and placement samplers read it.
#pragma once

#include <string>

namespace methods::manipulation {

// Pre-grasp (hover) pose: the grip site at least kHoverHeight above the grasp point and kTopClearance above the
// object's top (PreGraspHeight).
constexpr double kHoverHeight = 0.06;   // m
constexpr double kTopClearance = 0.05;  // m

// How to pick one kind of object.
struct GraspSpec {
  double grip_dz = 0;          // grip-site height above the grasp reference point (object origin or handle), m
  double top = 0;              // object top above its origin, m (the hover pose clears it)
  bool at_handle = false;      // grasp reference = the object's "<name>_handle_site" (nuts)
  int symmetry = 0;            // closing-axis alignment: 0 none (can), 1 along local y mod pi, 2 local x or y mod pi/2
  double footprint = 0;        // horizontal radius, m (keeps placements off compartment walls)
  double carry_z = 0;          // object origin height while carrying, m (clears bin walls / pegs)
  double release_z = 0;        // object origin height at release, m
  bool handle_to_robot = false; // nuts: turn the handle toward the robot base while carrying (keeps the arm off
                                // full stretch over the far pegs)
  bool square = false;          // square nut: the carried yaw must be 0 mod pi/2 to slide over the square peg
  double lift_skip_m = 0;       // tamp: this much of the lift is not collision-checked (0: tamp's 2 cm), m: an
                                // object that rests against a bin wall slides up along it (MW-BinPick's cube)
};

// The spec of a TaskInfo object name ("cube", "milk", "square_nut", ...). Throws std::invalid_argument naming
// an object that has none.
const GraspSpec& GraspSpecFor(const std::string& object_name);
// The spec of an object of a task of `suite` (TaskInfo::suite): robosuite's table above, or Meta-World's (the
// Sawyer's claws on the MW table at z 0: "cube" of MW-BinPick, "wrench" of MW-Assembly).
const GraspSpec& GraspSpecFor(const std::string& suite, const std::string& object_name);

// How far above the grasp point (grip-site height grasp_z, world, m) the hover pose sits for an object of `spec`
// whose origin is at height obj_z (world, m): kHoverHeight, or more so the grip site clears the object's top by
// kTopClearance.
double PreGraspHeight(const GraspSpec& spec, double obj_z, double grasp_z);

}  // namespace methods::manipulation

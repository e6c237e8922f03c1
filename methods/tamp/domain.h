// The symbolic half of `tamp`: a STRIPS domain of pick, place, push, turn and open operators over ground atoms
// such as "HandEmpty", "Holding(can)", "In(can,compartment3)", "On(square_nut,gold_peg)", "DoorOpen(door)",
// one problem per task (init from the privileged state, goal from the task's success test; TaskProblem), and
// a forward breadth-first search for the operator skeletons (PDDLStream's discrete layer;
// methods/tamp/README.md).
// Pure logic: no MuJoCo; TaskProblem reads only TaskInfo and State.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "envs/env.h"

namespace methods::tamp {

using Atom = std::string;           // a ground atom, e.g. "In(can,compartment3)"
using AtomSet = std::set<Atom>;

// Operator names of the domain.
enum class OpKind { kPick, kPlace, kPush, kTurn, kOpen };
const char* AsString(OpKind kind);  // "pick", "place", "push", "turn", "open"

// One ground operator: kind, arguments (object names), preconditions and effects.
struct Action {
  OpKind kind = OpKind::kPick;
  std::string object;               // the object acted on (pick/place/push: the movable object; turn/open: the articulated one)
  std::string region;               // place/push: the target region name; empty otherwise
  AtomSet pre, add, del;
  std::string Name() const;         // e.g. "place(can,compartment3)"
};

// A ground problem: the typed objects and static facts are already folded into `actions` by MakeProblem.
struct Problem {
  std::string name;
  AtomSet init;
  AtomSet goal;                     // conjunction
  std::vector<Action> actions;
};

// The typed objects of a problem; MakeProblem grounds the domain's operators over them.
struct Objects {
  std::vector<std::string> graspable;                         // movable objects a top/side grasp can pick
  std::vector<std::string> pushable;                          // movable objects pushed along the table
  std::vector<std::string> compartments;                      // bin compartments ("In")
  std::vector<std::string> pegs;                              // pegs ("On")
  std::vector<std::string> doors;                             // articulated: turn the latch, then open
  std::vector<std::pair<std::string, std::string>> fits;      // static Fits(object, region): allowed targets
};

// Grounds pick(o) {HandEmpty, Graspable(o)} -> {Holding(o), Lifted(o)} - {HandEmpty, In/On(o,*)};
// place(o,r) {Holding(o), Fits(o,r)} -> {In(o,r) or On(o,r), HandEmpty} - {Holding(o), Lifted(o)};
// push(o,r) {HandEmpty, Pushable(o), Fits(o,r)} -> {In(o,r)} - {In(o,*)};
// turn(d) {HandEmpty} -> {LatchTurned(d)}; open(d) {HandEmpty, LatchTurned(d)} -> {DoorOpen(d)}.
// Throws std::invalid_argument for a Fits pair naming an unknown object or region.
Problem MakeProblem(std::string name, const Objects& objects, AtomSet init, AtomSet goal);

// Breadth-first forward search: up to max_plans operator sequences of the shortest length that reach the goal
// (the alternatives are other orders or other targets, kept for backtracking). Empty when the goal is
// unreachable within max_depth operators.
std::vector<std::vector<Action>> FindPlans(const Problem& problem, int max_plans = 4, int max_depth = 12);

// The problem of a robosuite task at a privileged state: In/On facts from where the objects are now, the goal
// from the task's success test (e.g. RS-CanBread: In(bread,compartment0) & In(can,compartment1); RS-Lift:
// Lifted(cube)). Throws std::invalid_argument naming the task when it has no problem entry.
Problem TaskProblem(const envs::TaskInfo& task, const envs::State& state);
// Task names TaskProblem knows.
std::vector<std::string> TaskProblemNames();
// Whether TaskProblem knows `task_name`.
bool HasTaskProblem(const std::string& task_name);
// True when object `object` of `task` lies in region `region` at `state` (the region's success test, without
// the gripper-away part: compartments = inside robosuite's bin box, pegs = within 3 cm in xy and below 0.87 m).
bool InRegion(const envs::TaskInfo& task, const envs::State& state, int object, int region);

}  // namespace methods::tamp

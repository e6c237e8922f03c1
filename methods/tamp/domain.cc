#include "methods/tamp/domain.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <stdexcept>

#include "methods/tamp/scene.h"

namespace methods::tamp {
namespace {

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

bool Holds(const AtomSet& state, const AtomSet& atoms) {
  return std::all_of(atoms.begin(), atoms.end(), [&](const Atom& a) { return state.count(a) > 0; });
}

AtomSet Apply(const AtomSet& state, const Action& a) {
  AtomSet next = state;
  for (const Atom& d : a.del) next.erase(d);
  for (const Atom& d : a.add) next.insert(d);
  return next;
}

int FindObject(const envs::TaskInfo& task, const std::string& name) {
  for (size_t i = 0; i < task.objects.size(); ++i)
    if (task.objects[i].name == name) return static_cast<int>(i);
  return -1;
}
int FindRegion(const envs::TaskInfo& task, const std::string& name) {
  for (size_t i = 0; i < task.regions.size(); ++i)
    if (task.regions[i].name == name) return static_cast<int>(i);
  return -1;
}

// Goal table: which object must end in which region, read off each task's success test (envs/robosuite:
// PickPlaceSpec targets = (object, success compartment id), NutAssemblySpec = nut on its own peg).
struct GoalSpec {
  std::vector<std::pair<std::string, std::string>> placed;  // (object, region)
  std::vector<std::string> lifted;                          // objects to hold lifted (RS-Lift)
};
const std::map<std::string, GoalSpec>& Goals() {
  static const std::map<std::string, GoalSpec> goals = {
      {"RS-Lift", {{}, {"cube"}}},
      {"RS-Milk", {{{"milk", "compartment0"}}, {}}},
      {"RS-Bread", {{{"bread", "compartment1"}}, {}}},
      {"RS-Cereal", {{{"cereal", "compartment2"}}, {}}},
      {"RS-Can", {{{"can", "compartment3"}}, {}}},
      {"RS-CanBread", {{{"bread", "compartment0"}, {"can", "compartment1"}}, {}}},
      {"RS-CerealMilk", {{{"milk", "compartment0"}, {"cereal", "compartment1"}}, {}}},
      {"RS-NutSquare", {{{"square_nut", "gold_peg"}}, {}}},
      {"RS-NutRound", {{{"round_nut", "silver_peg"}}, {}}},
      {"RS-NutAssembly", {{{"square_nut", "gold_peg"}, {"round_nut", "silver_peg"}}, {}}},
      // Meta-World (envs/metaworld): the cube within 5 cm of the blue bin's origin; the ring down the peg.
      {"MW-BinPick", {{{"cube", "blue_bin"}}, {}}},
      {"MW-Assembly", {{{"wrench", "peg"}}, {}}},
  };
  return goals;
}

std::string RegionAtom(const std::string& object, const std::string& region) {
  return fmt::format("{}({},{})", IsCompartment(region) ? "In" : "On", object, region);
}

}  // namespace

const char* AsString(OpKind kind) {
  switch (kind) {
    case OpKind::kPick: return "pick";
    case OpKind::kPlace: return "place";
    case OpKind::kPush: return "push";
    case OpKind::kTurn: return "turn";
    case OpKind::kOpen: return "open";
  }
  return "?";
}

std::string Action::Name() const {
  return region.empty() ? fmt::format("{}({})", AsString(kind), object)
                        : fmt::format("{}({},{})", AsString(kind), object, region);
}

Problem MakeProblem(std::string name, const Objects& objects, AtomSet init, AtomSet goal) {
  std::vector<std::string> regions = objects.compartments;
  regions.insert(regions.end(), objects.pegs.begin(), objects.pegs.end());
  for (const auto& [o, r] : objects.fits) {
    if (!Contains(objects.graspable, o) && !Contains(objects.pushable, o))
      throw std::invalid_argument(fmt::format("tamp problem {}: Fits({},{}) names no movable object '{}'", name, o, r, o));
    if (!Contains(regions, r))
      throw std::invalid_argument(fmt::format("tamp problem {}: Fits({},{}) names no region '{}'", name, o, r, r));
  }
  Problem p;
  p.name = std::move(name);
  p.init = std::move(init);
  p.goal = std::move(goal);
  auto all_region_atoms = [&](const std::string& o) {
    AtomSet s;
    for (const std::string& r : regions) s.insert(RegionAtom(o, r));
    return s;
  };
  for (const std::string& o : objects.graspable) {
    Action pick{OpKind::kPick, o, "", {"HandEmpty"}, {fmt::format("Holding({})", o), fmt::format("Lifted({})", o)}, {}};
    pick.del = all_region_atoms(o);
    pick.del.insert("HandEmpty");
    p.actions.push_back(pick);
  }
  for (const auto& [o, r] : objects.fits) {
    if (!Contains(objects.graspable, o)) continue;
    p.actions.push_back(Action{OpKind::kPlace, o, r, {fmt::format("Holding({})", o)}, {RegionAtom(o, r), "HandEmpty"},
                               {fmt::format("Holding({})", o), fmt::format("Lifted({})", o)}});
  }
  for (const auto& [o, r] : objects.fits) {
    if (!Contains(objects.pushable, o)) continue;
    Action push{OpKind::kPush, o, r, {"HandEmpty"}, {RegionAtom(o, r)}, all_region_atoms(o)};
    push.del.erase(RegionAtom(o, r));
    p.actions.push_back(push);
  }
  for (const std::string& d : objects.doors) {
    p.actions.push_back(Action{OpKind::kTurn, d, "", {"HandEmpty"}, {fmt::format("LatchTurned({})", d)}, {}});
    p.actions.push_back(Action{OpKind::kOpen, d, "", {"HandEmpty", fmt::format("LatchTurned({})", d)},
                               {fmt::format("DoorOpen({})", d)}, {}});
  }
  return p;
}

std::vector<std::vector<Action>> FindPlans(const Problem& problem, int max_plans, int max_depth) {
  // BFS over states; a node keeps its action path. States seen at a shallower depth are not expanded again,
  // states at the same depth are (so that different orders of the same length all come out).
  struct Node {
    AtomSet state;
    std::vector<int> path;
  };
  std::vector<std::vector<Action>> plans;
  std::map<AtomSet, size_t> depth_seen;
  std::deque<Node> frontier{{problem.init, {}}};
  depth_seen[problem.init] = 0;
  size_t solution_depth = SIZE_MAX;
  while (!frontier.empty()) {
    Node node = std::move(frontier.front());
    frontier.pop_front();
    if (node.path.size() > solution_depth) break;
    if (Holds(node.state, problem.goal)) {
      solution_depth = node.path.size();
      std::vector<Action> plan;
      for (int i : node.path) plan.push_back(problem.actions[i]);
      plans.push_back(std::move(plan));
      if (static_cast<int>(plans.size()) >= max_plans) break;
      continue;
    }
    if (static_cast<int>(node.path.size()) >= max_depth) continue;
    for (size_t i = 0; i < problem.actions.size(); ++i) {
      const Action& a = problem.actions[i];
      if (!Holds(node.state, a.pre)) continue;
      AtomSet next = Apply(node.state, a);
      if (next == node.state) continue;
      const size_t d = node.path.size() + 1;
      auto it = depth_seen.find(next);
      if (it != depth_seen.end() && it->second < d) continue;
      depth_seen[next] = d;
      Node child{std::move(next), node.path};
      child.path.push_back(static_cast<int>(i));
      frontier.push_back(std::move(child));
    }
  }
  return plans;
}

bool InRegion(const envs::TaskInfo& task, const envs::State& state, int object, int region) {
  const envs::RegionInfo& r = task.regions.at(region);
  const Eigen::Vector3d p = state.objects.at(object).pos_w;
  const Eigen::Vector3d d = (p - r.center_w).cwiseAbs();
  if (IsCompartment(r.name)) return (d.array() < r.half_extent.array()).all();
  return d.x() < r.half_extent.x() && d.y() < r.half_extent.y() && p.z() < r.inside_below_z;
}

std::vector<std::string> TaskProblemNames() {
  std::vector<std::string> names;
  for (const auto& [name, goal] : Goals()) names.push_back(name);
  return names;
}

bool HasTaskProblem(const std::string& task_name) { return Goals().count(task_name) > 0; }

Problem TaskProblem(const envs::TaskInfo& task, const envs::State& state) {
  auto it = Goals().find(task.name);
  if (it == Goals().end())
    throw std::invalid_argument(fmt::format("tamp: no problem for task '{}' (known: {})", task.name,
                                            fmt::join(TaskProblemNames(), ", ")));
  Objects objects;
  for (const envs::ObjectInfo& o : task.objects)
    if (o.movable) objects.graspable.push_back(o.name);
  for (const envs::RegionInfo& r : task.regions) (IsCompartment(r.name) ? objects.compartments : objects.pegs).push_back(r.name);
  // Fits: any PickPlace object fits any compartment; a nut fits only its own peg (the square nut's hole clears
  // the square peg by 6.75 mm a side, the round peg is the other one).
  for (const std::string& o : objects.graspable) {
    for (const std::string& c : objects.compartments) objects.fits.emplace_back(o, c);
    if (o == "square_nut" && Contains(objects.pegs, "gold_peg")) objects.fits.emplace_back(o, "gold_peg");
    if (o == "round_nut" && Contains(objects.pegs, "silver_peg")) objects.fits.emplace_back(o, "silver_peg");
    if (o == "wrench" && Contains(objects.pegs, "peg")) objects.fits.emplace_back(o, "peg");  // MW-Assembly
  }
  AtomSet init{"HandEmpty"};
  for (size_t i = 0; i < task.objects.size(); ++i) {
    if (!task.objects[i].movable) continue;
    for (size_t r = 0; r < task.regions.size(); ++r)
      if (InRegion(task, state, static_cast<int>(i), static_cast<int>(r)))
        init.insert(RegionAtom(task.objects[i].name, task.regions[r].name));
  }
  AtomSet goal;
  for (const auto& [o, r] : it->second.placed) {
    if (FindObject(task, o) < 0 || FindRegion(task, r) < 0)
      throw std::logic_error(fmt::format("tamp: task {} has no object '{}' or region '{}'", task.name, o, r));
    goal.insert(RegionAtom(o, r));
  }
  for (const std::string& o : it->second.lifted) {
    if (FindObject(task, o) < 0) throw std::logic_error(fmt::format("tamp: task {} has no object '{}'", task.name, o));
    goal.insert(fmt::format("Lifted({})", o));
  }
  return MakeProblem(task.name, objects, std::move(init), std::move(goal));
}

}  // namespace methods::tamp

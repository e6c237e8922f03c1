// The registration table of the 11 robosuite tasks PSL evaluates. Horizons and reward scales from tasks.md §1-2.
// Plans and descriptions: the paper's App. G where they agree with the success test; the PickPlace bin numbers
// follow the official code's plans (PSL "bin k" = compartment id k-1), because App. G's bin numbers contradict
// the success bins (README, robosuite section).
#include "envs/robosuite/robosuite_tasks.h"

#include <fmt/format.h>

#include <functional>
#include <map>
#include <stdexcept>

namespace envs::robosuite {
namespace {

PickPlaceSpec SinglePick(const std::string& name, const PickObjectSpec& object, const std::string& label) {
  const int bin = object.default_bin;
  return PickPlaceSpec{name,
                       {{&object, bin}},
                       /*sample_all_four=*/true,
                       /*reward_scale=*/1.0,
                       /*horizon=*/50,
                       fmt::format("{} goes into bin {}.", label, bin + 1),
                       {{label, "grasp"}, {fmt::format("bin {}", bin + 1), "place"}}};
}

const std::map<std::string, std::function<std::unique_ptr<Task>()>>& Table() {
  static const std::map<std::string, std::function<std::unique_ptr<Task>()>> table = {
      {"RS-Lift", [] { return MakeLiftTask(); }},
      {"RS-Door", [] { return MakeDoorTask(); }},
      {"RS-Can", [] { return MakePickPlaceTask(SinglePick("RS-Can", kCan, "can")); }},
      {"RS-Milk", [] { return MakePickPlaceTask(SinglePick("RS-Milk", kMilk, "milk")); }},
      {"RS-Bread", [] { return MakePickPlaceTask(SinglePick("RS-Bread", kBread, "bread slice")); }},
      {"RS-Cereal", [] { return MakePickPlaceTask(SinglePick("RS-Cereal", kCereal, "cereal")); }},
      // robosuite keeps the list order Milk, Bread, Cereal, Can: objects = [Bread, Can], bins 0 and 1.
      {"RS-CanBread",
       [] {
         return MakePickPlaceTask(PickPlaceSpec{
             "RS-CanBread", {{&kBread, 0}, {&kCan, 1}}, false, 4.0, 100, "can goes into bin 2, bread slice in bin 1.",
             {{"can", "grasp"}, {"bin 2", "place"}, {"bread slice", "grasp"}, {"bin 1", "place"}}});
       }},
      {"RS-CerealMilk",
       [] {
         return MakePickPlaceTask(PickPlaceSpec{
             "RS-CerealMilk", {{&kMilk, 0}, {&kCereal, 1}}, false, 4.0, 100, "milk goes into bin 1, cereal in bin 2.",
             {{"milk", "grasp"}, {"bin 1", "place"}, {"cereal", "grasp"}, {"bin 2", "place"}}});
       }},
      {"RS-NutSquare",
       [] {
         return MakeNutAssemblyTask(NutAssemblySpec{"RS-NutSquare", true, false, 1.0, 50,
                                                    "The gold nut goes on the gold peg.",
                                                    {{"gold nut", "grasp"}, {"gold peg", "place"}}});
       }},
      {"RS-NutRound",
       [] {
         return MakeNutAssemblyTask(NutAssemblySpec{"RS-NutRound", false, true, 1.0, 50,
                                                    "The silver nut goes on the silver peg.",
                                                    {{"silver nut", "grasp"}, {"silver peg", "place"}}});
       }},
      {"RS-NutAssembly",
       [] {
         return MakeNutAssemblyTask(NutAssemblySpec{
             "RS-NutAssembly", true, true, 2.0, 100,
             "The silver nut goes on the silver peg and the gold nut goes on the gold peg.",
             {{"silver nut", "grasp"}, {"silver peg", "place"}, {"gold nut", "grasp"}, {"gold peg", "place"}}});
       }},
  };
  return table;
}

}  // namespace

std::vector<std::string> RobosuiteTaskNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Table()) names.push_back(name);
  return names;
}

std::unique_ptr<Task> MakeRobosuiteTask(const std::string& name) {
  auto it = Table().find(name);
  if (it == Table().end()) throw std::invalid_argument(fmt::format("unknown robosuite task '{}'", name));
  return it->second();
}

}  // namespace envs::robosuite

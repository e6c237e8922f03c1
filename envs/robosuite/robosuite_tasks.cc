// The registration table of the 11 robosuite tasks PSL evaluates. Horizons and reward scales: envs/robosuite/
// README.md ("Episodes"); descriptions and plans verbatim from the paper's App. G. The PickPlace compartments
// carry per-task labels that make App. G's bin numbers name the success compartments (envs/robosuite/README.md,
// "Where we chose").
#include "envs/robosuite/robosuite_tasks.h"

#include <fmt/format.h>

#include <functional>
#include <map>
#include <stdexcept>

namespace envs::robosuite {
namespace {

// App. G's single-object bin numbers fit one layout: milk -> "bin 2" (id 0), bread -> "bin 4" (id 1),
// cereal -> "bin 3" (id 2), can -> "bin 1" (id 3).
const std::array<std::string, 4> kSingleBinLabels = {"bin 2", "bin 4", "bin 3", "bin 1"};

PickPlaceSpec SinglePick(const std::string& name, const PickObjectSpec& object, const std::string& label) {
  const std::string bin = kSingleBinLabels[object.default_bin];
  return PickPlaceSpec{name,
                       {{&object, object.default_bin}},
                       /*sample_all_four=*/true,
                       /*reward_scale=*/1.0,
                       /*horizon=*/50,
                       fmt::format("{} goes into {}.", label, bin),
                       {{label, "grasp"}, {bin, "place"}},
                       kSingleBinLabels};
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
             "RS-CanBread", {{&kBread, 0}, {&kCan, 1}}, false, 4.0, 100, "can goes into bin 1, bread slice in bin 4.",
             {{"can", "grasp"}, {"bin 1", "place"}, {"bread slice", "grasp"}, {"bin 4", "place"}},
             {"bin 4", "bin 1", "bin 2", "bin 3"}});
       }},
      {"RS-CerealMilk",
       [] {
         return MakePickPlaceTask(PickPlaceSpec{
             "RS-CerealMilk", {{&kMilk, 0}, {&kCereal, 1}}, false, 4.0, 100,
             "milk goes into in bin 2, cereal in bin 3.",
             {{"cereal", "grasp"}, {"bin 3", "place"}, {"milk", "grasp"}, {"bin 2", "place"}},
             {"bin 2", "bin 3", "bin 1", "bin 4"}});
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

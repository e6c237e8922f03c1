// Hand-built TaskInfo fixtures mirroring the robosuite scenes (objects, bins, pegs, door), for grounding tests
// that must not wait for the registered envs.
#pragma once

#include <string>
#include <vector>

#include "envs/env.h"

namespace test_llm {

inline envs::ObjectInfo Object(std::string name, std::vector<std::string> labels, bool movable = true) {
  envs::ObjectInfo o;
  o.name = std::move(name);
  o.labels = std::move(labels);
  o.movable = movable;
  return o;
}

inline envs::RegionInfo Region(std::string name, std::vector<std::string> labels, int object_index = -1) {
  envs::RegionInfo r;
  r.name = std::move(name);
  r.labels = std::move(labels);
  r.object_index = object_index;
  return r;
}

// PickPlace: the four objects on the left table and the four bin compartments (robosuite bin1..bin4).
inline envs::TaskInfo PickPlaceScene(const std::string& name) {
  envs::TaskInfo t;
  t.name = name;
  t.suite = "robosuite";
  t.objects = {Object("milk", {"milk", "milk carton"}), Object("bread", {"bread", "bread slice"}),
               Object("cereal", {"cereal", "cereal box"}), Object("can", {"can", "red can", "soda can"})};
  for (int i = 1; i <= 4; ++i) {
    t.regions.push_back(Region("bin" + std::to_string(i), {"bin " + std::to_string(i), "bin" + std::to_string(i)}));
  }
  return t;
}

// NutAssembly: two nuts and two fixed pegs; each peg is also the placement region around it.
inline envs::TaskInfo NutScene(const std::string& name) {
  envs::TaskInfo t;
  t.name = name;
  t.suite = "robosuite";
  t.objects = {Object("square_nut", {"gold nut", "square nut", "gold square nut"}),
               Object("round_nut", {"silver nut", "round nut", "silver round nut"}),
               Object("peg1", {"gold peg", "square peg"}, false), Object("peg2", {"silver peg", "round peg"}, false)};
  t.regions = {Region("peg1", {"gold peg"}, 2), Region("peg2", {"silver peg"}, 3)};
  return t;
}

inline envs::TaskInfo LiftScene() {
  envs::TaskInfo t;
  t.name = "RS-Lift";
  t.suite = "robosuite";
  t.objects = {Object("cube", {"red cube", "cube"})};
  return t;
}

inline envs::TaskInfo DoorScene() {
  envs::TaskInfo t;
  t.name = "RS-Door";
  t.suite = "robosuite";
  t.objects = {Object("door", {"door"}, false)};
  t.regions = {Region("door_handle", {"door handle", "handle"}, 0)};
  return t;
}

// The fixture for an RS task name (the scene App. G's plan for it talks about).
inline envs::TaskInfo RsScene(const std::string& task) {
  if (task == "RS-Lift") return LiftScene();
  if (task == "RS-Door") return DoorScene();
  if (task.rfind("RS-Nut", 0) == 0) return NutScene(task);
  return PickPlaceScene(task);
}

}  // namespace test_llm

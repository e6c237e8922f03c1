#include "methods/manipulation/grasp_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace methods::manipulation {

const GraspSpec& GraspSpecFor(const std::string& object_name) {
  // grip_dz keeps the hand (0.043 m above the grip site) off tall objects and the fingertips off the floor.
  static const std::map<std::string, GraspSpec> specs = {
      // grip_dz  top   handle sym footprint carry_z release_z handle_to_robot square
      {"cube", {0.0, 0.021, false, 2, 0.03, 0.88, 0.0, false}},
      {"milk", {0.038, 0.072, false, 2, 0.03, 1.0, 0.907, false}},
      {"bread", {0.0, 0.024, false, 2, 0.032, 0.955, 0.86, false}},
      {"cereal", {0.045, 0.075, false, 1, 0.053, 1.005, 0.91, false}},
      {"can", {0.01, 0.04, false, 0, 0.025, 0.97, 0.875, false}},
      {"square_nut", {0.002, 0.01, true, 1, 0.0, 0.99, 0.86, true, true}},
      {"round_nut", {0.002, 0.01, true, 1, 0.0, 0.99, 0.86, true, false}},
  };
  auto it = specs.find(object_name);
  if (it == specs.end())
    throw std::invalid_argument(fmt::format("manipulation: no grasp spec for object '{}' (known: cube, milk, bread, "
                                            "cereal, can, square_nut, round_nut)", object_name));
  return it->second;
}

double PreGraspHeight(const GraspSpec& spec, double obj_z, double grasp_z) {
  return std::max(kHoverHeight, obj_z + spec.top + kTopClearance - grasp_z);
}

}  // namespace methods::manipulation

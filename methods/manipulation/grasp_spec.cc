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

const GraspSpec& GraspSpecFor(const std::string& suite, const std::string& object_name) {
  if (suite != "metaworld") return GraspSpecFor(object_name);
  // envs/metaworld/README.md: the Sawyer's pads are 9 cm tall and reach the fingertips (the grip site); the hand
  // body, 4.5 cm above the tips, stays above each task's hand bound (z 0.05; BinPick 0.07).
  static const std::map<std::string, GraspSpec> specs = {
      // BinPick cube (half 0.02, origin at z 0.03 on the red bin's floor): tips at its centre (hand 0.075); carried
      // with its origin at 0.14 (bin walls 6 cm high), released 5 mm above its rest height in the blue bin.
      // The reset leaves it against a wall at the box's extremes: the first 7 cm of its lift (until its bottom
      // clears the 6 cm walls by the checker's margin) are not checked.
      {"cube", {0.0, 0.02, false, 2, 0.02, 0.14, 0.035, false, false, 0.07}},
      // Assembly wrench, gripped at its handle site 1 cm below the handle's centre line (hand 0.055); the ring
      // (outer radius ~0.067) carried at 0.16 over the 0.1 m peg top and let go with its origin at 0.06, on the
      // peg (the ring then drops to the table).
      {"wrench", {-0.01, 0.02, true, 0, 0.067, 0.16, 0.06, false}},
  };
  auto it = specs.find(object_name);
  if (it == specs.end())
    throw std::invalid_argument(fmt::format("manipulation: no Meta-World grasp spec for object '{}' (known: cube, "
                                            "wrench)", object_name));
  return it->second;
}

double PreGraspHeight(const GraspSpec& spec, double obj_z, double grasp_z) {
  return std::max(kHoverHeight, obj_z + spec.top + kTopClearance - grasp_z);
}

}  // namespace methods::manipulation

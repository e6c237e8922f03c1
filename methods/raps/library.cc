#include "methods/raps/library.h"

#include <fmt/format.h>

#include <sstream>

namespace methods::raps {
namespace {

PrimitiveSpec Axis(const char* name, int slot, Eigen::Vector3d axis) {
  return {name, slot, 1, Routine::kMoveAxis, axis};
}

// Splits on commas and trims spaces; empty entries are kept (an error for the caller).
std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const size_t b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? "" : item.substr(b, e - b + 1));
  }
  return out;
}

std::string Names(const Library& library) {
  std::string s;
  for (const PrimitiveSpec& p : library.primitives) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

}  // namespace

int Library::Find(std::string_view name) const {
  for (int i = 0; i < num_primitives(); ++i)
    if (primitives[i].name == name) return i;
  return -1;
}

const Library& RobosuiteLibrary() {
  // RAPS's robosuite table (methods/raps/README.md, "Library"): slot order and signs as there; "left" is -y,
  // "forward" is +x in the robosuite world frame.
  static const Library lib = [] {
    Library l;
    l.suite = "robosuite";
    l.controller = "osc_pose";
    l.primitives = {
        {"move_delta_ee_pose", 0, 3, Routine::kMoveDelta, Eigen::Vector3d::Zero()},
        {"top_grasp", 3, 1, Routine::kTopGrasp, -Eigen::Vector3d::UnitZ()},
        Axis("lift", 4, Eigen::Vector3d::UnitZ()),
        Axis("drop", 5, -Eigen::Vector3d::UnitZ()),
        Axis("move_left", 6, -Eigen::Vector3d::UnitY()),
        Axis("move_right", 7, Eigen::Vector3d::UnitY()),
        Axis("move_forward", 8, Eigen::Vector3d::UnitX()),
        Axis("move_backward", 9, -Eigen::Vector3d::UnitX()),
        {"open_gripper", 0, 0, Routine::kOpenGripper, Eigen::Vector3d::Zero()},
        {"close_gripper", 0, 0, Routine::kCloseGripper, Eigen::Vector3d::Zero()},
    };
    l.arg_dim = 10;
    // Every robosuite table (Lift, Door, the bins, the pegs) lies inside; z from the table top to 0.5 m above it.
    l.workspace = {Eigen::Vector3d(-0.35, -0.50, 0.80), Eigen::Vector3d(0.35, 0.50, 1.30)};
    return l;
  }();
  return lib;
}

const Library* LibraryForSuite(const std::string& suite) {
  if (suite == RobosuiteLibrary().suite) return &RobosuiteLibrary();
  return nullptr;
}

std::vector<std::string> LibrarySuites() { return {RobosuiteLibrary().suite}; }

PrimitiveSelection ParsePrimitiveSelection(const std::string& text, const Library& library) {
  PrimitiveSelection sel;
  if (text == "all") {
    for (int i = 0; i < library.num_primitives(); ++i) sel.enabled.push_back(i);
    return sel;
  }
  std::vector<char> on(library.num_primitives(), 0);
  for (const std::string& entry : SplitList(text)) {
    const size_t colon = entry.find(':');
    const std::string name = entry.substr(0, colon);
    const int index = library.Find(name);
    if (index < 0) {
      sel.error = fmt::format("unknown {} primitive '{}'; valid: all, or a list of {}", library.suite, name,
                              Names(library));
      return sel;
    }
    if (colon != std::string::npos) {
      const std::string n = entry.substr(colon + 1);
      const int want = library.primitives[index].arg_count;
      if (n != std::to_string(want)) {
        sel.error = fmt::format("{} primitive '{}' takes {} argument(s), not '{}'", library.suite, name, want, n);
        return sel;
      }
    }
    if (on[index]) {
      sel.error = fmt::format("primitive '{}' is listed twice", name);
      return sel;
    }
    on[index] = 1;
  }
  for (int i = 0; i < library.num_primitives(); ++i)
    if (on[i]) sel.enabled.push_back(i);
  if (sel.enabled.empty()) sel.error = "lists no primitive; valid: all, or a list of " + Names(library);
  return sel;
}

}  // namespace methods::raps

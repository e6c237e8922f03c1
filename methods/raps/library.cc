#include "methods/raps/library.h"

#include <fmt/format.h>

#include <sstream>

namespace methods::raps {
namespace {

PrimitiveSpec Axis(const char* name, int slot, Eigen::Vector3d axis) {
  return {name, slot, 1, Routine::kMoveAxis, axis, GotoGripper::kClosed};
}

PrimitiveSpec NoArgs(const char* name, Routine routine) { return {name, 0, 0, routine, Eigen::Vector3d::Zero()}; }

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
        {"move_delta_ee_pose", 0, 3, Routine::kMoveDelta, Eigen::Vector3d::Zero(), GotoGripper::kClosed},
        {"top_grasp", 3, 1, Routine::kTopGrasp, -Eigen::Vector3d::UnitZ()},
        Axis("lift", 4, Eigen::Vector3d::UnitZ()),
        Axis("drop", 5, -Eigen::Vector3d::UnitZ()),
        Axis("move_left", 6, -Eigen::Vector3d::UnitY()),
        Axis("move_right", 7, Eigen::Vector3d::UnitY()),
        Axis("move_forward", 8, Eigen::Vector3d::UnitX()),
        Axis("move_backward", 9, -Eigen::Vector3d::UnitX()),
        NoArgs("open_gripper", Routine::kOpenGripper),
        NoArgs("close_gripper", Routine::kCloseGripper),
    };
    l.arg_dim = 10;
    // Every robosuite table (Lift, Door, the bins, the pegs) lies inside; z from the table top to 0.5 m above it.
    l.workspace = {Eigen::Vector3d(-0.35, -0.50, 0.80), Eigen::Vector3d(0.35, 0.50, 1.30)};
    return l;
  }();
  return lib;
}

const Library& MetaWorldLibrary() {
  // RAPS's Meta-World table (methods/raps/README.md, "Library: Meta-World"): "left" is -x, "forward" is +y in the
  // Meta-World world frame; move_delta_ee_pose and top_x_y_grasp keep the gripper as it is, the other moves close it.
  static const Library lib = [] {
    Library l;
    l.suite = "metaworld";
    l.controller = "mocap_xyz";
    l.primitives = {
        {"move_delta_ee_pose", 0, 3, Routine::kMoveDelta, Eigen::Vector3d::Zero(), GotoGripper::kKeep},
        {"top_x_y_grasp", 3, 3, Routine::kTopXYGrasp, Eigen::Vector3d::Zero(), GotoGripper::kKeep},
        Axis("lift", 6, Eigen::Vector3d::UnitZ()),
        Axis("drop", 7, -Eigen::Vector3d::UnitZ()),
        Axis("move_left", 8, -Eigen::Vector3d::UnitX()),
        Axis("move_right", 9, Eigen::Vector3d::UnitX()),
        Axis("move_forward", 10, Eigen::Vector3d::UnitY()),
        Axis("move_backward", 11, -Eigen::Vector3d::UnitY()),
        NoArgs("open_gripper", Routine::kOpenGripper),
        NoArgs("close_gripper", Routine::kCloseGripper),
    };
    l.arg_dim = 12;
    // RAPS: a goto runs 300 sim steps, close 300, open 200; one env step here is 5 sim steps.
    l.caps = {60, 60, 40};
    // The fingertip midpoint (Obs::ee_pos_w) over the widest hand bounds of the four tasks: the hand body's box
    // (-0.5, 0.4, 0.05)-(0.5, 1, 0.5) shifted down by the 4.5 cm from the hand to the tips. The env clips the mocap
    // to each task's own box (MW-BinPick: hand z from 0.07).
    l.workspace = {Eigen::Vector3d(-0.5, 0.4, 0.005), Eigen::Vector3d(0.5, 1.0, 0.455)};
    l.command = {0.5, 0.01};
    return l;
  }();
  return lib;
}

const Library* LibraryForSuite(const std::string& suite) {
  if (suite == RobosuiteLibrary().suite) return &RobosuiteLibrary();
  if (suite == MetaWorldLibrary().suite) return &MetaWorldLibrary();
  return nullptr;
}

std::vector<std::string> LibrarySuites() { return {RobosuiteLibrary().suite, MetaWorldLibrary().suite}; }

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

#include "envs/core/robot.h"

#include <fmt/format.h>

#include <functional>
#include <map>
#include <stdexcept>

#include "envs/core/free_hand.h"
#include "envs/core/panda.h"
#include "envs/core/sawyer.h"

namespace envs {
namespace {

constexpr ControllerKind kAllControllers[] = {ControllerKind::kOscPose, ControllerKind::kJointTarget,
                                              ControllerKind::kMocapPose, ControllerKind::kMocapPosition};

const std::map<std::string, std::function<std::unique_ptr<Robot>()>>& Robots() {
  static const std::map<std::string, std::function<std::unique_ptr<Robot>()>> robots = {
      {panda::kRobotName, MakePandaRobot},
      {free_hand::kRobotName, MakeFreeHandRobot},
      {sawyer::kRobotName, MakeSawyerRobot},
  };
  return robots;
}

}  // namespace

const char* AsString(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kOscPose: return "osc_pose";
    case ControllerKind::kJointTarget: return "joint_target";
    case ControllerKind::kMocapPose: return "mocap_pose";
    case ControllerKind::kMocapPosition: return "mocap_xyz";
  }
  return "unknown";
}

ControllerKind ControllerFromString(const std::string& name) {
  std::vector<std::string> valid;
  for (ControllerKind kind : kAllControllers) {
    if (name == AsString(kind)) return kind;
    valid.push_back(AsString(kind));
  }
  throw std::invalid_argument(fmt::format("unknown controller '{}' (valid: {})", name, fmt::join(valid, ", ")));
}

int ArmActionDim(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kOscPose:
    case ControllerKind::kMocapPose: return 6;
    case ControllerKind::kMocapPosition: return 3;
    case ControllerKind::kJointTarget: break;
  }
  throw std::logic_error(fmt::format("controller '{}' is not an action space of Step()", AsString(kind)));
}

std::vector<std::string> RobotNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Robots()) names.push_back(name);
  return names;
}

std::unique_ptr<Robot> MakeRobot(const std::string& name) {
  const auto it = Robots().find(name);
  if (it == Robots().end())
    throw std::invalid_argument(fmt::format("unknown robot '{}' (known: {})", name, fmt::join(RobotNames(), ", ")));
  return it->second();
}

}  // namespace envs

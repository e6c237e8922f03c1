// A free-floating parallel gripper driven by a mocap body: the second robot description, used by the core test
// tasks to keep envs/core and the Env API robot-agnostic, and the pattern of Meta-World's Sawyer (a hand welded to
// a mocap body, with arm joints that only follow it).
//
// The hand hangs from a base at RobotPlacement::base_pos_w on six passive joints (x, y, z slides, then yaw, pitch,
// roll hinges about the grip site: these are its "arm joints" for IK, planning and teleporting) and is welded to
// the mocap body "hand0_mocap". Each env step the mocap controller moves the mocap body and the weld pulls the
// hand after it; the arm joints get gravity compensation, so the weld alone sets the pose. At zero joints the grip
// site is at the base and the fingers point down (-z), closing along world y. Fingers, pads and servos copy the
// Panda gripper's (opening = left - right joint, 0.08 open), so grasp tests and scripts carry over.
// Internal to envs/ (and its tests).
#pragma once

#include <memory>

#include "envs/core/robot.h"

namespace envs {

// The robot "free_hand" (robot.h).
std::unique_ptr<Robot> MakeFreeHandRobot();

}  // namespace envs

namespace envs::free_hand {

inline constexpr const char* kRobotName = "free_hand";
constexpr int kArmDof = 6;
inline constexpr const char* kRootBody = "hand0_base";
inline constexpr const char* kHandBody = "hand0_hand";
inline constexpr const char* kMocapBody = "hand0_mocap";
inline constexpr const char* kGripSite = "hand0_grip_site";
// Slide travel from the base (x, y, z), m, and hinge ranges (yaw, pitch, roll), rad.
inline constexpr double kSlideLo[3] = {-0.5, -0.5, -0.35};
inline constexpr double kSlideHi[3] = {0.5, 0.5, 0.4};
inline constexpr double kYawRange = 3.14159;
inline constexpr double kTiltRange = 1.2;  // pitch and roll

}  // namespace envs::free_hand

// Meta-World's Sawyer as MJCF from primitive geoms (envs/metaworld/README.md, "The Sawyer"): the 7-joint arm with
// Meta-World's link offsets, joint ranges, damping and inertials, whose hand is welded to the mocap body
// "sawyer_mocap" so that the arm joints only follow it (they have no motors; the mocap controller compensates
// their gravity). The two-claw gripper: pads of half (0.045, 0.003, 0.015) with friction 2, claw slides with
// damping 1000 and armature 100, position servos kp 400 over ctrlranges [-1, 1] driven directly by the action.
// Arm links are visual only (as in Meta-World); the hand, claws and pads collide (contype 2 / conaffinity 1).
//
// At zero joints the arm points along +x; Meta-World's tasks put the hand over the table at +y. Fingers close along
// the hand's y axis (world y with the fingers down). The finger joints are shifted so that opening = left - right
// joint is 0.07 m fully open and 0 closed (the claw travel: 3 cm left, 4 cm right, as in Meta-World).
// Internal to envs/ (and its tests).
#pragma once

#include <memory>

#include "envs/core/robot.h"

namespace envs {

// The robot "sawyer" (robot.h).
std::unique_ptr<Robot> MakeSawyerRobot();

}  // namespace envs

namespace envs::sawyer {

inline constexpr const char* kRobotName = "sawyer";
constexpr int kArmDof = 7;
inline constexpr const char* kRootBody = "sawyer_base";
inline constexpr const char* kHandBody = "sawyer_hand";
inline constexpr const char* kMocapBody = "sawyer_mocap";
inline constexpr const char* kGripSite = "sawyer_grip_site";          // between the fingertips, fixed in the hand
inline constexpr const char* kLeftTipSite = "sawyer_left_tip";        // Meta-World's leftEndEffector
inline constexpr const char* kRightTipSite = "sawyer_right_tip";      // Meta-World's rightEndEffector
inline constexpr const char* kLeftPadBody = "sawyer_left_pad";        // Meta-World's leftpad (caging reward)
inline constexpr const char* kRightPadBody = "sawyer_right_pad";
inline constexpr const char* kLeftFingerActuator = "sawyer_left_finger_act";
inline constexpr const char* kRightFingerActuator = "sawyer_right_finger_act";
// The mocap (and hand) orientation with the fingers pointing down, w x y z: Meta-World's (1, 0, 1, 0) / sqrt(2).
inline constexpr double kHandDownQuat[4] = {0.70710678118654757, 0.0, 0.70710678118654757, 0.0};
// Fingertips (and the grip site) below the hand body origin along the fingers, m.
constexpr double kTipOffset = 0.045;
// Mocap step per unit action, m (Meta-World's action_scale 1/100).
constexpr double kMocapStep = 0.01;

}  // namespace envs::sawyer

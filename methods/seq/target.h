// Target end-effector poses per stage (paper Sec. 3.4; the official per-task rules: methods/psl/README.md, "What the
// official code does"): an approach offset added to the target's position and an orientation rule (keep the reset
// orientation, a top grasp aligned with the object's yaw, or a side grasp). Pure geometry: positions come in already
// estimated.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "methods/seq/stage_end.h"

namespace methods::seq {

enum class Orientation {
  kResetEe,    // the end-effector orientation at reset
  kTopGrasp,   // reset orientation turned about world z so the fingers close across the object (yaw + pi/2)
  kSideGrasp,  // reset orientation turned -pi/2 about world x: the gripper points along -y (RS-Door's handle)
};

// How one (task, condition) approaches its target.
struct ApproachRule {
  Eigen::Vector3d offset_w = Eigen::Vector3d::Zero();  // added to the target position, world, m
  Orientation orientation = Orientation::kResetEe;
  std::string site_suffix;  // non-empty: aim at the object's site "<object name><suffix>" (nut handles) instead
                            // of the object's origin; vision adds the site's offset from the origin (sim pose)
  // The target position (after the offset) is clamped into this box, world, m; empty (the default): no clamp.
  // MW-BinPick keeps the open claws clear of the red bin's walls, as its scripted oracle does.
  Eigen::AlignedBox3d clamp_w;
};

// The rule of a robosuite or Meta-World task (by TaskInfo::name) and condition; tasks or conditions without a rule get the
// default (no offset, reset orientation), which is what the official code does for its other tasks.
ApproachRule RuleFor(const std::string& task, Condition condition);

// The target pose: position + rule offset, orientation per rule. object_yaw: the object's yaw about world z, rad
// (from the simulator in both pose modes, as in the official vision mode).
struct TargetPose {
  Eigen::Vector3d pos_w = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat_w = Eigen::Quaterniond::Identity();
};
TargetPose ApplyRule(const ApproachRule& rule, const Eigen::Vector3d& target_pos_w, double object_yaw,
                     const Eigen::Quaterniond& reset_ee_quat_w);

// Yaw of a rotation about world z: the angle of its x axis projected on the xy plane.
double YawOf(const Eigen::Quaterniond& q);

}  // namespace methods::seq

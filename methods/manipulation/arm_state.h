// What manipulation methods read of the robot in an Env: the arm joints now, their limits, and the gripper's
// closing axis. The Sequencing Module, tamp and the scripted oracle use these.
#pragma once

#include <Eigen/Core>

#include "envs/env.h"
#include "methods/planning/joint_planner.h"

namespace methods::manipulation {

// Joint limits (MuJoCo jnt_range) of the env's arm joints, in Env::arm_qpos_adr() order, rad. Throws
// std::logic_error naming the task when an arm joint has no limits.
planning::JointLimits ArmLimits(const envs::Env& env);
// The arm joints now, in Env::arm_qpos_adr() order, rad.
Eigen::VectorXd ArmJoints(const envs::Env& env);
// Unit vector from the right to the left finger pad, world frame (the gripper's closing axis).
Eigen::Vector3d ClosingAxis(const envs::Env& env);

}  // namespace methods::manipulation

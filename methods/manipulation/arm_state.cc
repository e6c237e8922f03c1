#include "methods/manipulation/arm_state.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace methods::manipulation {

planning::JointLimits ArmLimits(const envs::Env& env) {
  const envs::RobotInfo& robot = env.robot();
  for (int i = 0; i < robot.arm_dof(); ++i)
    if (!std::isfinite(robot.arm_lower[i]) || !std::isfinite(robot.arm_upper[i]))
      throw std::logic_error(fmt::format("task {}: arm joint {} of robot {} (qpos {}) has no limits", env.task().name,
                                         i, robot.name, robot.arm_qpos_adr[i]));
  return {robot.arm_lower, robot.arm_upper};
}

Eigen::VectorXd ArmJoints(const envs::Env& env) {
  const std::vector<int> adr = env.arm_qpos_adr();
  Eigen::VectorXd q(adr.size());
  for (size_t i = 0; i < adr.size(); ++i) q[i] = env.data()->qpos[adr[i]];
  return q;
}

Eigen::Vector3d ClosingAxis(const envs::Env& env) {
  const mjData* d = env.data();
  const int l = env.robot().left_pad_geoms.front();
  const int r = env.robot().right_pad_geoms.front();
  const Eigen::Vector3d left(d->geom_xpos[3 * l], d->geom_xpos[3 * l + 1], d->geom_xpos[3 * l + 2]);
  const Eigen::Vector3d right(d->geom_xpos[3 * r], d->geom_xpos[3 * r + 1], d->geom_xpos[3 * r + 2]);
  return (left - right).normalized();
}

}  // namespace methods::manipulation

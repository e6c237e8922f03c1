#include "methods/manipulation/arm_state.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <stdexcept>
#include <vector>

#include "envs/robosuite/rs_common.h"

namespace methods::manipulation {

planning::JointLimits ArmLimits(const envs::Env& env) {
  const mjModel* m = env.model();
  const std::vector<int> adr = env.arm_qpos_adr();
  planning::JointLimits limits{Eigen::VectorXd(adr.size()), Eigen::VectorXd(adr.size())};
  for (size_t i = 0; i < adr.size(); ++i) {
    int joint = -1;
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_qposadr[j] == adr[i]) joint = j;
    if (joint < 0 || !m->jnt_limited[joint])
      throw std::logic_error(fmt::format("task {}: arm joint at qpos {} has no limits", env.task().name, adr[i]));
    limits.lower[i] = m->jnt_range[2 * joint];
    limits.upper[i] = m->jnt_range[2 * joint + 1];
  }
  return limits;
}

Eigen::VectorXd ArmJoints(const envs::Env& env) {
  const std::vector<int> adr = env.arm_qpos_adr();
  Eigen::VectorXd q(adr.size());
  for (size_t i = 0; i < adr.size(); ++i) q[i] = env.data()->qpos[adr[i]];
  return q;
}

Eigen::Vector3d ClosingAxis(const envs::Env& env) {
  const envs::robosuite::RobotHandles robot = envs::robosuite::FindRobotHandles(env.model());
  const mjData* d = env.data();
  const int l = robot.left_pad_geoms.front();
  const int r = robot.right_pad_geoms.front();
  const Eigen::Vector3d left(d->geom_xpos[3 * l], d->geom_xpos[3 * l + 1], d->geom_xpos[3 * l + 2]);
  const Eigen::Vector3d right(d->geom_xpos[3 * r], d->geom_xpos[3 * r + 1], d->geom_xpos[3 * r + 2]);
  return (left - right).normalized();
}

}  // namespace methods::manipulation

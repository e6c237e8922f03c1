#include "methods/scripted/oracle_policy.h"

#include <fmt/format.h>

#include <mujoco/mujoco.h>

#include <stdexcept>

#include "envs/robosuite/rs_common.h"
#include "methods/scripted/door_script.h"
#include "methods/scripted/pick_place_script.h"

namespace methods::scripted {

Eigen::Vector3d ClosingAxis(const envs::Env& env) {
  const envs::robosuite::RobotHandles robot = envs::robosuite::FindRobotHandles(env.model());
  const mjData* d = env.data();
  const int l = robot.left_pad_geoms.front();
  const int r = robot.right_pad_geoms.front();
  const Eigen::Vector3d left(d->geom_xpos[3 * l], d->geom_xpos[3 * l + 1], d->geom_xpos[3 * l + 2]);
  const Eigen::Vector3d right(d->geom_xpos[3 * r], d->geom_xpos[3 * r + 1], d->geom_xpos[3 * r + 2]);
  return (left - right).normalized();
}

std::unique_ptr<OraclePolicy> MakeOraclePolicy(const envs::Env& env, const envs::Obs& reset_obs) {
  const std::string& task = env.task().name;
  if (task == "RS-Door") return std::make_unique<DoorScript>(env, reset_obs);
  if (task.rfind("RS-", 0) == 0) return std::make_unique<PickPlaceScript>(env, reset_obs);
  throw std::invalid_argument(fmt::format("scripted: no oracle script for task '{}'", task));
}

}  // namespace methods::scripted

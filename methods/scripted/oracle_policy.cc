#include "methods/scripted/oracle_policy.h"

#include <fmt/format.h>

#include <stdexcept>

#include "methods/scripted/door_script.h"
#include "methods/scripted/metaworld_script.h"
#include "methods/scripted/pick_place_script.h"

namespace methods::scripted {

std::unique_ptr<OraclePolicy> MakeOraclePolicy(const envs::Env& env, const envs::Obs& reset_obs) {
  const std::string& task = env.task().name;
  if (task == "RS-Door") return std::make_unique<DoorScript>(env, reset_obs);
  if (task.rfind("RS-", 0) == 0) return std::make_unique<PickPlaceScript>(env, reset_obs);
  if (env.task().suite == "metaworld") return MakeMetaWorldScript(env);
  throw std::invalid_argument(fmt::format("scripted: no oracle script for task '{}'", task));
}

}  // namespace methods::scripted

#include "methods/e2e/e2e_config.h"

namespace methods::e2e {

const harness::ParamTable<E2EConfig>& E2EParamTable() {
  using C = E2EConfig;
  static const auto table =
      harness::ParamTable<C>("e2e.")
          .Enum(PSL_FIELD(C, obs), kE2EObsNames,
                "global view: every object's world pose + proprioception, or the agentview camera; +local / "
                "+wrist adds the local view (objects in the hand's frame / the wrist camera: Fig. C.5)")
          .Int(PSL_FIELD(C, action_repeat), 1, 100, "env steps per agent action (paper: 2 for E2E)")
          .Int(PSL_FIELD(C, horizon), 0, 100000, "env steps per episode (official E2E: 500); 0 = the task's PSL horizon");
  return table;
}

}  // namespace methods::e2e

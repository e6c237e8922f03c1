// The raps.* ParamTable: every field declared once, the registered specs are the table's, and raps carries every
// rl.* key (its learner's).
#include <gtest/gtest.h>

#include "methods/method.h"
#include "methods/raps/raps_config.h"
#include "methods/rl/config.h"
#include "tests/harness/param_table_checks.h"

namespace methods::raps {
namespace {

TEST(RapsParams, DeclaredOnceAndTheLearnersKeysToo) {
  const MethodInfo* info = FindMethod("raps");
  ASSERT_NE(info, nullptr);
  test_params::ExpectDeclaredOnce(RapsParamTable(), test_params::WithPrefix(info->params, "raps."));
  EXPECT_EQ(test_params::WithPrefix(info->params, "rl.").size(), rl::RlParamSpecs().size());
  EXPECT_EQ(info->params.size(), RapsParamTable().size() + rl::RlParamSpecs().size());
  EXPECT_TRUE(info->check_cell);
  const RapsConfig c = RapsParamTable().Read(test_params::Defaults(info->params));
  EXPECT_EQ(c.learner, Learner::kDrQV2);
  EXPECT_EQ(c.obs, RapsObs::kStateGlobal);
  EXPECT_EQ(c.horizon, 0);
  EXPECT_DOUBLE_EQ(c.expl_prob, 0.3);
}

}  // namespace
}  // namespace methods::raps

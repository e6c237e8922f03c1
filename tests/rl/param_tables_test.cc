// The parameter tables of the learners: rl.* (DrQ-v2), e2e.*, and random.* (a testing method, declared the same
// way): every field declared once, defaults read back, enums parsed when the config is read.
#include <gtest/gtest.h>

#include "methods/e2e/e2e_config.h"
#include "methods/method.h"
#include "methods/random/random_method.h"
#include "methods/rl/config.h"
#include "tests/harness/param_table_checks.h"

namespace methods {
namespace {

std::vector<harness::ParamSpec> RegisteredWithPrefix(const std::string& method, const std::string& prefix) {
  return test_params::WithPrefix(FindMethod(method)->params, prefix);
}

TEST(ParamTables, RlDeclaresEveryFieldOnce) {
  // DrQV2Config::planned_agent_steps is derived by the trainer (train_episodes x episode length), not a parameter.
  constexpr std::size_t kDerived = 1;
  test_params::ExpectDeclaredOnce(rl::RlParamTable(), rl::RlParamSpecs(), kDerived);
  test_params::ExpectDeclaredOnce(rl::RlParamTable(), RegisteredWithPrefix("e2e", "rl."), kDerived);
  test_params::ExpectDeclaredOnce(rl::RlParamTable(), RegisteredWithPrefix("psl", "rl."), kDerived);
}

TEST(ParamTables, E2EDeclaresEveryFieldOnce) {
  test_params::ExpectDeclaredOnce(e2e::E2EParamTable(), RegisteredWithPrefix("e2e", "e2e."));
}

TEST(ParamTables, RandomDeclaresEveryFieldOnce) {
  test_params::ExpectDeclaredOnce(RandomParamTable(), RegisteredWithPrefix("random", "random."));
  EXPECT_EQ(FindMethod("random")->params.size(), RandomParamTable().size());
}

TEST(ParamTables, ModesAreParsedWhenTheConfigIsRead) {
  harness::ParamSet p = test_params::Defaults(rl::RlParamSpecs());
  EXPECT_EQ(rl::ConfigFromParams(p).device, rl::Device::kAuto);
  p.Set("rl.device", std::string("cuda"));
  EXPECT_EQ(rl::ConfigFromParams(p).device, rl::Device::kCuda);
  p.Set("rl.device", std::string("tpu"));
  EXPECT_THROW(rl::ConfigFromParams(p), std::invalid_argument);

  harness::ParamSet e = test_params::Defaults(e2e::E2EParamTable().Specs());
  e.Set("e2e.obs", std::string("fixed"));
  e.Set("e2e.horizon", int64_t{0});  // the PSL-horizon arm
  const e2e::E2EConfig c = e2e::E2EParamTable().Read(e);
  EXPECT_EQ(c.obs, e2e::E2EObs::kFixed);
  EXPECT_EQ(c.horizon, 0);
  EXPECT_EQ(c.action_repeat, 2);

  harness::ParamSet r = test_params::Defaults(RandomParamTable().Specs());
  r.Set("random.debug_fail", std::string("segfault"));
  EXPECT_EQ(RandomParamTable().Read(r).debug_fail, DebugFail::kSegfault);
}

}  // namespace
}  // namespace methods

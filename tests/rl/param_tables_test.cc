// The parameter tables of the learners: rl.* (DrQ-v2), e2e.*, psl.* with the Sequencing Module's seq.*, and random.*
// (a testing method, declared the same way): every field declared once, defaults read back, enums parsed when the
// config is read.
#include <gtest/gtest.h>

#include "methods/e2e/e2e_config.h"
#include "methods/method.h"
#include "methods/psl/learn_config.h"
#include "methods/random/random_method.h"
#include "methods/rl/config.h"
#include "methods/seq/config.h"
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

TEST(ParamTables, PslAndSeqDeclareEveryFieldOnce) {
  test_params::ExpectDeclaredOnce(psl::PslParamTable(), RegisteredWithPrefix("psl", "psl."));
  test_params::ExpectDeclaredOnce(seq::SeqParamTable(), RegisteredWithPrefix("psl", "seq."));
  // psl's own keys come first, then seq.*, llm.*, rl.* (the order `psl-harness params psl` shows).
  const std::vector<harness::ParamSpec>& all = FindMethod("psl")->params;
  EXPECT_EQ(all.front().name, "psl.obs");
  EXPECT_EQ(all[psl::PslParamTable().size()].name, "seq.pose");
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

  harness::ParamSet q = test_params::Defaults(FindMethod("psl")->params);
  q.Set("psl.obs", std::string("wrist+fixed"));
  q.Set("psl.stage_termination", std::string("timeout"));
  q.Set("psl.plan", std::string("task"));
  const psl::PslConfig pc = psl::PslParamTable().Read(q);
  EXPECT_EQ(pc.obs, psl::PslObs::kWristFixed);
  EXPECT_EQ(pc.stage_termination, seq::StageEndMode::kTimeoutOnly);
  EXPECT_EQ(pc.plan, psl::PlanChoice::kTask);
  q.Set("seq.pose", std::string("vision"));
  q.Set("seq.planner", std::string("rrtconnect"));
  q.Set("seq.collision", std::string("sim"));
  q.Set("seq.exec", std::string("track"));
  q.Set("seq.motion_plan", false);
  const seq::SeqConfig sc = seq::SeqParamTable().Read(q);
  EXPECT_EQ(sc.pose, seq::PoseSource::kVision);
  EXPECT_EQ(sc.planner, planning::Planner::kRrtConnect);
  EXPECT_EQ(sc.collision, seq::Collision::kSim);
  EXPECT_EQ(sc.exec, seq::Exec::kTrack);
  EXPECT_FALSE(sc.motion_plan);
  q.Set("seq.exec", std::string("fly"));
  EXPECT_THROW(seq::SeqParamTable().Read(q), std::invalid_argument);

  harness::ParamSet r = test_params::Defaults(RandomParamTable().Specs());
  r.Set("random.debug_fail", std::string("segfault"));
  EXPECT_EQ(RandomParamTable().Read(r).debug_fail, DebugFail::kSegfault);
}

}  // namespace
}  // namespace methods

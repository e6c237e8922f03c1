#include "grid_fixture.h"

namespace grid_test {

using harness::BoolParam;
using harness::ChoiceParam;
using harness::FloatParam;
using harness::IntParam;

namespace {
harness::ParamSpec AddedLater(harness::ParamSpec spec) {
  spec.added_later = true;
  return spec;
}
}  // namespace

const harness::GridSchema& Schema() {
  static const harness::GridSchema schema = [] {
    harness::GridSchema s;
    s.methods = {
        {"e2e", "end-to-end DrQ-v2",
         {IntParam("rl.batch_size", 256, 1, 4096, "batch size"),
          IntParam("e2e.action_repeat", 2, 1, 8, "action repeat")},
         nullptr},
        {"psl", "plan-seq-learn",
         {FloatParam("seq.pose_noise_sigma", 0.0, 0.0, 1.0, "pose noise, m"),
          ChoiceParam("psl.obs", "state", {"state", "rgb_wrist", "rgb_global"}, "policy observation"),
          ChoiceParam("psl.stage_termination", "condition", {"condition", "timeout"}, "stage end"),
          IntParam("rl.batch_size", 256, 1, 4096, "batch size"),
          BoolParam("psl.use_llm", false, "query the LLM"),
          AddedLater(FloatParam("psl.late", 0.5, 0, 1, "a key added later"))},
         nullptr},
        {"random", "uniform random actions", {}, nullptr},
        {"saycan", "LLM planning with fixed skills",
         {FloatParam("seq.pose_noise_sigma", 0.0, 0.0, 1.0, "pose noise, m")},
         nullptr},
    };
    s.tasks = {"K-MS-3", "RS-Can", "RS-Door", "RS-Lift", "RS-NutAssembly", "RS-NutRound"};
    return s;
  }();
  return schema;
}

const harness::BudgetPresets& Budgets() {
  static const harness::BudgetPresets budgets = harness::ParseBudgets(R"(
smoke: {doc: CI, train_episodes: 2, eval_every: 2, eval_episodes: 2, seeds: 1, cell_timeout_s: 60}
quick: {doc: laptop, train_episodes: 300, eval_every: 50, eval_episodes: 10, seeds: 3, cell_timeout_s: 3600}
paper: {doc: cluster, train_episodes: 10000, eval_every: 250, eval_episodes: 10, seeds: 7, cell_timeout_s: 0}
)", "exp/budgets.yaml");
  return budgets;
}

harness::Grid Load(const std::string& yaml, const std::optional<std::string>& budget_override) {
  return harness::LoadGridText(yaml, "exp/test.yaml", Budgets(), Schema(), budget_override);
}

}  // namespace grid_test

// Helpers for the learner tests: a tiny cell of a registered method on a real task, run it, and compare an
// interrupted-and-resumed run with an uninterrupted one.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "envs/registry.h"
#include "methods/method.h"
#include "tests/rl/memory_recorder.h"

namespace methods::rl::testing {

// A cell of `method` on `task` with every declared default, tiny learner settings and `overrides`.
inline CellContext TinyCell(const std::string& method, const std::string& task, int64_t episodes,
                     const std::map<std::string, harness::ParamValue>& overrides) {
  const MethodInfo* info = FindMethod(method);
  if (info == nullptr) throw std::logic_error("method '" + method + "' is not registered");
  CellContext ctx;
  ctx.task = task;
  ctx.seed = 3;
  for (const auto& p : info->params) ctx.params.Set(p.name, p.default_value);
  const std::map<std::string, harness::ParamValue> tiny = {
      {"rl.hidden_dim", int64_t{32}},     {"rl.batch_size", int64_t{16}}, {"rl.num_seed_frames", int64_t{20}},
      {"rl.num_expl_steps", int64_t{10}}, {"rl.threads", int64_t{1}},     {"rl.device", std::string("cpu")}};
  for (const auto& [k, v] : tiny) ctx.params.Set(k, v);
  for (const auto& [k, v] : overrides) ctx.params.Set(k, v);
  ctx.budget.name = "test";
  ctx.budget.train_episodes = episodes;
  ctx.budget.eval_every = 2;
  ctx.budget.eval_episodes = 2;
  ctx.make_env = envs::MakeEnvFactory(task);
  return ctx;
}

inline void RunCell(const CellContext& ctx, MemoryRecorder* rec) {
  FindMethod(ctx.params.Has("psl.obs") ? "psl" : "e2e")->make()->Run(ctx, *rec);
}

inline std::vector<double> TrainReturns(const MemoryRecorder& rec) {
  std::vector<double> out;
  for (const auto& e : rec.Phase("train")) out.push_back(e.ret);
  return out;
}

// Kills a cell after `stop_after` training episodes (a stop request), reruns it on the same checkpoint folder,
// and compares with an uninterrupted run: same curve, no point twice, the episode counter continues.
inline void ExpectResumeMatchesUninterrupted(const CellContext& ctx, const std::string& name, int stop_after) {
  MemoryRecorder full(ScratchDir(name + "_full"));
  RunCell(ctx, &full);
  const std::string dir = ScratchDir(name + "_split");
  MemoryRecorder first(dir, stop_after), second(dir);
  RunCell(ctx, &first);
  EXPECT_EQ(static_cast<int>(first.Phase("train").size()), stop_after);
  RunCell(ctx, &second);
  const auto resumed = second.Phase("train");
  ASSERT_FALSE(resumed.empty());
  EXPECT_EQ(resumed.front().index, stop_after);  // continues, does not restart at 0
  std::vector<harness::CurvePoint> joined = first.curve;
  joined.insert(joined.end(), second.curve.begin(), second.curve.end());
  ASSERT_EQ(joined.size(), full.curve.size());
  for (size_t i = 0; i < joined.size(); ++i) {
    EXPECT_EQ(joined[i].episodes, full.curve[i].episodes);
    EXPECT_EQ(joined[i].env_steps, full.curve[i].env_steps);
    EXPECT_EQ(joined[i].return_mean, full.curve[i].return_mean) << "point " << i;
  }
  std::vector<double> returns = TrainReturns(first), tail = TrainReturns(second);
  returns.insert(returns.end(), tail.begin(), tail.end());
  EXPECT_EQ(returns, TrainReturns(full));
}

}  // namespace methods::rl::testing

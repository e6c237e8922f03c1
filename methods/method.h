// The Method API and the method registry. The harness knows methods only through this header:
// a name, a parameter schema, and a factory. Learners train and call the shared evaluation protocol;
// planners only evaluate. Everyone reports through the Recorder.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "envs/env.h"
#include "harness/api/params.h"
#include "harness/api/recorder.h"

namespace methods {

// Resolved budget of one cell (values from experiments/budgets.yaml, overridable per grid under `fixed:`).
struct Budget {
  std::string name;              // preset name: smoke | quick | paper
  int64_t train_episodes = 0;    // training episodes per cell (0 for pure planners)
  int64_t eval_every = 0;        // evaluate every this many training episodes
  int64_t eval_episodes = 0;     // episodes per evaluation point
  int64_t seeds = 1;             // seeds per (method, task) when a grid says `seed: budget`
  double cell_timeout_s = 0;     // wall-clock limit per cell attempt, 0 = none
};

// What a cell gives its method.
struct CellContext {
  std::string task;              // task name, e.g. "RS-Can"
  uint64_t seed = 0;             // cell seed
  harness::ParamSet params;      // every declared parameter, defaults filled in
  Budget budget;
  envs::EnvFactory make_env;     // fresh env instances of `task`
  // Set by `psl-harness video`: run evaluation episode `replay_eval_episode` (its index within an evaluation
  // point, 0 .. eval_episodes - 1) once, with the learner's latest checkpoint (the untrained policy when there is
  // none), and nothing else: no training, no other episodes, no checkpoint written.
  std::optional<int64_t> replay_eval_episode;
};

class Method {
 public:
  virtual ~Method() = default;
  // Runs the whole cell (train + evaluate, or evaluate only). Expected failures are recorded as metrics;
  // a thrown exception fails the cell.
  virtual void Run(const CellContext& ctx, harness::Recorder& recorder) = 0;
};

// What is wrong with one cell's parameters when a value must fit the cell's task (e.g. primitive names against the
// task suite's library), which the declarations alone cannot check.
struct ParamProblem {
  std::string key;      // the parameter at fault, e.g. "raps.primitives"
  std::string message;  // what is wrong and what would be valid
};

struct MethodInfo {
  std::string name;                           // e.g. "psl"
  std::string doc;                            // one line
  std::vector<harness::ParamSpec> params;     // every key the method reads, with defaults
  std::function<std::unique_ptr<Method>()> make;
  bool learns = true;                         // false: evaluates once (eval_episodes), ignores train_episodes
  // Optional: checks a resolved cell (its task and every parameter) when the grid loads; nothing when it fits.
  // The grid loader reports a problem as a usage error at the key's line (exit 2).
  std::function<std::optional<ParamProblem>(const std::string& task, const harness::ParamSet& params)> check_cell = {};
};

// All registered methods, sorted by name. Defined in methods/registry.cc, which lists every method explicitly.
const std::vector<MethodInfo>& Methods();
// nullptr when unknown.
const MethodInfo* FindMethod(const std::string& name);

}  // namespace methods

// tamp-trace TASK [EPISODES] [key=value ...]: runs `tamp` episodes on the shared evaluation seeds of cell seed 0
// and prints, per episode, success, failure reason, env steps, planning time and the steps of each executed
// segment. A development tool for reading failure breakdowns; results for tables come from psl-harness.
#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

#include "envs/registry.h"
#include "methods/evaluation.h"
#include "methods/tamp/tamp_method.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: tamp-trace TASK [EPISODES] [tamp.key=value ...]\n";
    return 2;
  }
  const std::string task = argv[1];
  const int episodes = argc > 2 ? std::atoi(argv[2]) : 5;
  const methods::MethodInfo info = methods::TampMethod();
  std::map<std::string, harness::ParamValue> values;
  for (const auto& spec : info.params) values[spec.name] = spec.default_value;
  for (int i = 3; i < argc; ++i) {
    const std::string kv = argv[i];
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || !values.count(kv.substr(0, eq))) {
      std::cerr << "tamp-trace: bad parameter '" << kv << "' (expected tamp.key=value)\n";
      return 2;
    }
    const std::string key = kv.substr(0, eq), v = kv.substr(eq + 1);
    const harness::ParamValue& def = values[key];
    if (std::holds_alternative<int64_t>(def)) values[key] = static_cast<int64_t>(std::stoll(v));
    else if (std::holds_alternative<double>(def)) values[key] = std::stod(v);
    else values[key] = v;
  }
  const auto config = methods::tamp::TampParamTable().Read(harness::ParamSet(values));
  const auto env = envs::MakeEnv(task);
  int ok = 0;
  for (int i = 0; i < episodes; ++i) {
    const uint64_t seed = methods::EvalEpisodeSeed(0, i);
    const methods::tamp::TampEpisode ep = methods::tamp::RunTampEpisode(*env, seed, config);
    ok += ep.outcome.success ? 1 : 0;
    std::string rejects;
    for (const auto& [where, n] : ep.rejects) rejects += fmt::format(" {}:{}", where, n);
    std::string final_pos;
    const envs::State state = env->GetState();
    for (size_t o = 0; o < env->task().objects.size(); ++o)
      if (env->task().objects[o].movable)
        final_pos += fmt::format(" {}=({:.3f},{:.3f},{:.3f})", env->task().objects[o].name, state.objects[o].pos_w.x(),
                                 state.objects[o].pos_w.y(), state.objects[o].pos_w.z());
    std::cout << fmt::format("{} ep {} {} {} steps {} plan {:.2f}s replans {} | {} | rejects{} | end{}\n", task, i,
                             ep.outcome.success ? "OK  " : "FAIL", ep.failure, ep.outcome.length, ep.plan_time_s,
                             ep.replans, ep.trace, rejects, final_pos);
  }
  std::cout << fmt::format("{}: {}/{} succeeded\n", task, ok, episodes);
  return 0;
}

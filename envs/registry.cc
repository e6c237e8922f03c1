#include "envs/registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>

namespace envs {
namespace {

// name -> builder. Suites add their tasks here (envs/robosuite fills this table).
const std::map<std::string, std::function<std::unique_ptr<Env>()>>& Table() {
  static const std::map<std::string, std::function<std::unique_ptr<Env>()>> table = {};
  return table;
}

}  // namespace

std::vector<std::string> TaskNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Table()) names.push_back(name);
  return names;
}

bool HasTask(const std::string& name) { return Table().count(name) > 0; }

std::unique_ptr<Env> MakeEnv(const std::string& name) {
  auto it = Table().find(name);
  if (it == Table().end()) throw std::invalid_argument(fmt::format("unknown task '{}'", name));
  return it->second();
}

EnvFactory MakeEnvFactory(const std::string& name) {
  if (!HasTask(name)) throw std::invalid_argument(fmt::format("unknown task '{}'", name));
  return [name] { return MakeEnv(name); };
}

}  // namespace envs

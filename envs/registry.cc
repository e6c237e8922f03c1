#include "envs/registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>

#include "envs/core/mujoco_env.h"
#include "envs/metaworld/metaworld_tasks.h"
#include "envs/robosuite/robosuite_tasks.h"

namespace envs {
namespace {

// name -> builder: every suite's tasks, each wrapped in the generic MuJoCo Env.
const std::map<std::string, std::function<std::unique_ptr<Env>()>>& Table() {
  static const std::map<std::string, std::function<std::unique_ptr<Env>()>> table = [] {
    std::map<std::string, std::function<std::unique_ptr<Env>()>> all;
    for (const std::string& name : robosuite::RobosuiteTaskNames())
      all[name] = [name] { return MakeMujocoEnv(robosuite::MakeRobosuiteTask(name)); };
    for (const std::string& name : metaworld::MetaWorldTaskNames())
      all[name] = [name] { return MakeMujocoEnv(metaworld::MakeMetaWorldTask(name)); };
    return all;
  }();
  return table;
}

// Case-insensitive edit distance, for "did you mean" hints.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string UnknownTaskMessage(const std::string& name) {
  std::string nearest;
  size_t best = std::string::npos;
  for (const auto& [candidate, make] : Table()) {
    const size_t d = EditDistance(name, candidate);
    if (d < best) {
      best = d;
      nearest = candidate;
    }
  }
  if (nearest.empty()) return fmt::format("unknown task '{}' (no tasks are registered)", name);
  return fmt::format("unknown task '{}' (did you mean '{}'? `psl-harness list tasks` shows all)", name, nearest);
}

}  // namespace

std::vector<std::string> TaskNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Table()) names.push_back(name);
  return names;
}

bool HasTask(const std::string& name) {
  return TaskOptionError(name).empty() && Table().count(ParseTaskRef(name).base) > 0;
}

std::unique_ptr<Env> MakeEnv(const std::string& name) {
  const TaskRef ref = ParseTaskRef(name);
  auto it = Table().find(ref.base);
  if (it == Table().end()) throw std::invalid_argument(UnknownTaskMessage(ref.base));
  if (ref.goal >= 0) return MakeMujocoEnv(metaworld::MakeMetaWorldTask(ref.base, ref.goal));
  return it->second();
}

TaskRef ParseTaskRef(const std::string& name) {
  TaskRef ref;
  const size_t at = name.find('@');
  ref.base = name.substr(0, at);
  if (at == std::string::npos) return ref;
  const std::string option = name.substr(at + 1);
  const size_t eq = option.find('=');
  const std::string key = option.substr(0, eq);
  if (key != "goal" || eq == std::string::npos)
    throw std::invalid_argument(fmt::format("task '{}': unknown option '{}' (valid: goal=N, a Meta-World goal "
                                            "index 0-{})", name, option, metaworld::kNumGoals - 1));
  if (ref.base.rfind("MW-", 0) != 0)
    throw std::invalid_argument(fmt::format("task '{}': option 'goal' is for Meta-World (MW-*) tasks only", name));
  const std::string value = option.substr(eq + 1);
  size_t used = 0;
  long goal = -1;
  try {
    goal = std::stol(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size())
    throw std::invalid_argument(fmt::format("task '{}': goal '{}' is not an integer (valid: 0-{})", name, value,
                                            metaworld::kNumGoals - 1));
  if (goal < 0 || goal >= metaworld::kNumGoals)
    throw std::invalid_argument(fmt::format("task '{}': goal index {} is outside 0-{} (Meta-World has {} fixed goals "
                                            "per task)", name, goal, metaworld::kNumGoals - 1, metaworld::kNumGoals));
  ref.goal = static_cast<int>(goal);
  return ref;
}

std::string TaskOptionError(const std::string& name) {
  try {
    ParseTaskRef(name);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

EnvFactory MakeEnvFactory(const std::string& name) {
  if (const std::string why = TaskOptionError(name); !why.empty()) throw std::invalid_argument(why);
  if (!HasTask(name)) throw std::invalid_argument(UnknownTaskMessage(ParseTaskRef(name).base));
  return [name] { return MakeEnv(name); };
}

}  // namespace envs

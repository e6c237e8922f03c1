#include "envs/metaworld/metaworld_tasks.h"

#include <fmt/format.h>

#include <functional>
#include <map>
#include <stdexcept>

namespace envs::metaworld {
namespace {

const std::map<std::string, std::function<std::unique_ptr<Task>(int)>>& Table() {
  static const std::map<std::string, std::function<std::unique_ptr<Task>(int)>> table = {
      {"MW-Assembly", MakeAssemblyTask},
      {"MW-BinPick", MakeBinPickTask},
      {"MW-Disassemble", MakeDisassembleTask},
      {"MW-Hammer", MakeHammerTask},
  };
  return table;
}

}  // namespace

std::vector<std::string> MetaWorldTaskNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Table()) names.push_back(name);
  return names;
}

std::unique_ptr<Task> MakeMetaWorldTask(const std::string& name, int goal) {
  const auto it = Table().find(name);
  if (it == Table().end())
    throw std::invalid_argument(fmt::format("unknown Meta-World task '{}' (valid: {})", name,
                                            fmt::join(MetaWorldTaskNames(), ", ")));
  return it->second(goal);
}

}  // namespace envs::metaworld

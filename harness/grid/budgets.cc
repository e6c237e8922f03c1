#include "harness/grid/budgets.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include "harness/api/errors.h"
#include "harness/grid/yaml.h"

namespace harness {

const ParamTable<methods::Budget>& BudgetTable() {
  using B = methods::Budget;
  static const auto table =
      ParamTable<B>("")
          .Int(PSL_FIELD(B, train_episodes), 0, std::nullopt, "training episodes per cell (0 for pure planners)")
          .Int(PSL_FIELD(B, eval_every), 1, std::nullopt, "evaluate every this many training episodes")
          .Int(PSL_FIELD(B, eval_episodes), 1, std::nullopt, "episodes per evaluation point")
          .Int(PSL_FIELD(B, seeds), 1, 1000,
               "seeds per (method, task, ...) when a grid says `seed: budget` or has no seed")
          .Float(PSL_FIELD(B, cell_timeout_s), 0, std::nullopt, "wall-clock limit per cell attempt in seconds, 0 = none");
  return table;
}

methods::Budget ShownBudgetDefaults() {
  methods::Budget b;
  b.eval_every = 1;     // methods::Budget{} has 0 (no evaluation points), which is outside the key's range
  b.eval_episodes = 1;  // likewise
  return b;
}

const std::vector<ParamSpec>& BudgetKeys() {
  static const std::vector<ParamSpec> keys = BudgetTable().Specs(ShownBudgetDefaults());
  return keys;
}

const ParamSpec* FindBudgetKey(const std::string& name) {
  for (const ParamSpec& key : BudgetKeys())
    if (key.name == name) return &key;
  return nullptr;
}

std::vector<std::string> BudgetKeyNames() { return BudgetTable().Keys(); }

void SetBudgetValue(const std::string& key, const ParamValue& value, methods::Budget* budget) {
  if (!BudgetTable().Has(key)) throw std::logic_error(fmt::format("'{}' is not a budget key", key));
  BudgetTable().Set(key, value, budget);
}

ParamValue GetBudgetValue(const methods::Budget& budget, const std::string& key) {
  if (!BudgetTable().Has(key)) throw std::logic_error(fmt::format("'{}' is not a budget key", key));
  return BudgetTable().Get(budget, key);
}

nlohmann::json BudgetToJson(const methods::Budget& budget) {
  nlohmann::json out = {{"name", budget.name}};
  for (const ParamSpec& key : BudgetKeys()) {
    ParamValue v = GetBudgetValue(budget, key.name);
    if (auto* i = std::get_if<int64_t>(&v)) out[key.name] = *i;
    else out[key.name] = std::get<double>(v);
  }
  return out;
}

namespace {

methods::Budget ParsePreset(const std::string& name, const YAML::Node& key_node, const YAML::Node& body,
                            const std::string& file, std::string* doc) {
  if (!body.IsMap()) grid_yaml::Fail(file, grid_yaml::LineOf(body, key_node), name, "a preset must be a map of budget keys");
  methods::Budget budget;
  budget.name = name;
  std::vector<std::string> seen;
  std::vector<std::string> allowed = BudgetKeyNames();
  allowed.push_back("doc");
  for (auto it = body.begin(); it != body.end(); ++it) {
    std::string key = it->first.Scalar();
    std::string path = name + "." + key;
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      grid_yaml::Fail(file, it->first, path, "duplicated key");
    seen.push_back(key);
    if (key == "doc") {
      *doc = grid_yaml::ScalarText(it->second, file, path, it->first);
      continue;
    }
    const ParamSpec* spec = FindBudgetKey(key);
    if (!spec) grid_yaml::Fail(file, it->first, path, "unknown budget key" + grid_yaml::DidYouMean(key, allowed) +
                                                          "; budget keys: " + grid_yaml::JoinNames(BudgetKeyNames()));
    SetBudgetValue(key, grid_yaml::ConvertScalar(it->second, *spec, file, path, it->first), &budget);
  }
  for (const std::string& key : BudgetKeyNames())
    if (std::find(seen.begin(), seen.end(), key) == seen.end())
      grid_yaml::Fail(file, key_node, name, fmt::format("preset does not set '{}' (every preset sets every budget key)", key));
  return budget;
}

}  // namespace

BudgetPresets ParseBudgets(const std::string& yaml_text, const std::string& path) {
  YAML::Node root = grid_yaml::ParseText(yaml_text, path);
  if (!root.IsMap()) grid_yaml::Fail(path, root, "", "a budgets file is a map of preset name -> budget keys");
  static const std::regex kName("[A-Za-z0-9_-]+");
  BudgetPresets out;
  out.path = path;
  for (auto it = root.begin(); it != root.end(); ++it) {
    std::string name = it->first.Scalar();
    if (!std::regex_match(name, kName))
      grid_yaml::Fail(path, it->first, name, "preset names use letters, digits, '_' and '-' only");
    if (out.presets.count(name)) grid_yaml::Fail(path, it->first, name, "duplicated preset");
    std::string doc;
    out.presets[name] = ParsePreset(name, it->first, it->second, path, &doc);
    out.docs[name] = doc;
  }
  if (out.presets.empty()) grid_yaml::Fail(path, 1, "", "no budget presets defined");
  return out;
}

BudgetPresets LoadBudgets(const std::string& path) { return ParseBudgets(grid_yaml::ReadFile(path), path); }

std::string DefaultBudgetsPath(const std::string& grid_path) {
  // A grid outside experiments/ (a user's own file) still gets the project's presets.
  std::filesystem::path beside = std::filesystem::path(grid_path).parent_path() / "budgets.yaml";
  if (std::filesystem::exists(beside)) return beside.string();
  std::filesystem::path project = std::filesystem::path(PSL_SOURCE_DIR) / "experiments" / "budgets.yaml";
  if (std::filesystem::exists(project)) return project.string();
  throw UsageError(fmt::format("{}: no budgets.yaml next to the grid, and the project's {} is missing", grid_path,
                               project.string()));
}

}  // namespace harness

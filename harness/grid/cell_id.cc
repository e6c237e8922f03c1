// Cell identity: the canonical config JSON of a resolved cell, its sha256 id, and the way back from a stored
// config to a Cell (the worker runs cells from the database, never from the launcher's memory).
#include <fmt/format.h>
#include <openssl/evp.h>

#include <algorithm>
#include <stdexcept>

#include "harness/api/errors.h"
#include "harness/grid/grid.h"
#include "harness/grid/yaml.h"

namespace harness {

namespace {

[[noreturn]] void BadConfig(const std::string& what) {
  throw UsageError(fmt::format("stored cell config: {}", what));
}

// The value of `json` as `spec.type`, with the same leniency as the grid loader (an int for a float).
ParamValue FromJson(const nlohmann::json& json, const ParamSpec& spec, const std::string& where) {
  auto wrong = [&] {
    BadConfig(fmt::format("{}: expected {}, got {}", where, grid_yaml::TypeWithArticle(spec.type), json.dump()));
  };
  ParamValue value;
  switch (spec.type) {
    case ParamType::kBool:
      if (!json.is_boolean()) wrong();
      value = json.get<bool>();
      break;
    case ParamType::kInt:
      if (!json.is_number_integer()) wrong();
      value = json.get<int64_t>();
      break;
    case ParamType::kFloat:
      if (!json.is_number()) wrong();
      value = json.get<double>();
      break;
    case ParamType::kString:
      if (!json.is_string()) wrong();
      value = json.get<std::string>();
      break;
  }
  std::string problem = grid_yaml::CheckBounds(spec, value);
  if (!problem.empty()) BadConfig(fmt::format("{}: {}", where, problem));
  return value;
}

const nlohmann::json& Field(const nlohmann::json& object, const std::string& key, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) BadConfig(fmt::format("{}missing '{}'", where, key));
  return object.at(key);
}

// Every declared key must be present and nothing else: a parameter added or removed since the cell was stored
// changes what the cell means, so the cell must be launched again from its grid. The exception: `optional` keys
// (ParamSpec::added_later), which a config stored before them lacks and which then mean their default.
void CheckKeySet(const nlohmann::json& object, const std::vector<std::string>& declared, const std::string& where,
                 const std::vector<std::string>& optional = {}) {
  const auto has = [](const std::vector<std::string>& keys, const std::string& key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  };
  for (const std::string& key : declared)
    if (!object.contains(key) && !has(optional, key))
      BadConfig(fmt::format("{}.{}: declared now but missing from the stored config", where, key));
  for (const auto& [key, value] : object.items())
    if (!has(declared, key))
      BadConfig(fmt::format("{}.{}: not declared any more{}", where, key, grid_yaml::DidYouMean(key, declared)));
}

ParamSet ParamsFromJson(const nlohmann::json& params, const methods::MethodInfo& method) {
  if (!params.is_object()) BadConfig("params: expected an object");
  std::vector<std::string> declared, optional;
  for (const ParamSpec& spec : method.params) {
    declared.push_back(spec.name);
    if (spec.added_later) optional.push_back(spec.name);
  }
  CheckKeySet(params, declared, "params", optional);
  ParamSet out;
  for (const ParamSpec& spec : method.params) {
    if (!params.contains(spec.name)) {
      out.Set(spec.name, spec.default_value);  // added later, stored before: the default it ran with
      continue;
    }
    out.Set(spec.name, FromJson(params.at(spec.name), spec, "params." + spec.name));
  }
  return out;
}

methods::Budget BudgetFromJson(const nlohmann::json& budget) {
  if (!budget.is_object()) BadConfig("budget: expected an object");
  std::vector<std::string> declared = BudgetKeyNames();
  declared.push_back("name");
  CheckKeySet(budget, declared, "budget");
  methods::Budget out;
  if (!budget.at("name").is_string()) BadConfig("budget.name: expected a string");
  out.name = budget.at("name").get<std::string>();
  for (const ParamSpec& spec : BudgetKeys())
    SetBudgetValue(spec.name, FromJson(budget.at(spec.name), spec, "budget." + spec.name), &out);
  return out;
}

}  // namespace

nlohmann::json ParamValueToJson(const ParamValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

nlohmann::json CompleteParams(const nlohmann::json& params, const std::vector<ParamSpec>& specs) {
  nlohmann::json out = params;
  if (!out.is_object()) return out;
  for (const ParamSpec& spec : specs)
    if (spec.added_later && !out.contains(spec.name)) out[spec.name] = ParamValueToJson(spec.default_value);
  return out;
}

std::string CellId(const nlohmann::json& config) {
  std::string text = config.dump();
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(text.data(), text.size(), digest, &length, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("EVP_Digest(sha256) failed");
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

nlohmann::json CellConfig(const std::string& method, const std::string& task, uint64_t seed, const ParamSet& params,
                          const methods::Budget& budget, const std::vector<ParamSpec>& specs) {
  nlohmann::json json_params = nlohmann::json::object();
  for (const auto& [key, value] : params.values()) {
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
    if (spec != specs.end() && spec->added_later && value == spec->default_value) continue;
    json_params[key] = ParamValueToJson(value);
  }
  return {{"schema", kConfigSchemaVersion}, {"method", method},           {"task", task},
          {"seed", seed},                   {"params", json_params},     {"budget", BudgetToJson(budget)}};
}

Cell CellFromConfig(const nlohmann::json& config, const std::string& experiment) {
  return CellFromConfig(config, experiment, RegistrySchema());
}

Cell CellFromConfig(const nlohmann::json& config, const std::string& experiment, const GridSchema& schema) {
  if (!config.is_object()) BadConfig("expected a JSON object");
  std::vector<std::string> top = {"schema", "method", "task", "seed", "params", "budget"};
  CheckKeySet(config, top, "config");
  const nlohmann::json& version = Field(config, "schema", "");
  if (!version.is_number_integer() || version.get<int64_t>() != kConfigSchemaVersion)
    BadConfig(fmt::format("schema {} is not the current config schema {}", version.dump(), kConfigSchemaVersion));
  Cell cell;
  cell.experiment = experiment;
  const nlohmann::json& method = config.at("method");
  if (!method.is_string()) BadConfig("method: expected a string");
  cell.method = method.get<std::string>();
  const methods::MethodInfo* info = schema.FindMethod(cell.method);
  if (!info) BadConfig(fmt::format("method: unknown method '{}'{}", cell.method, grid_yaml::DidYouMean(cell.method, schema.MethodNames())));
  const nlohmann::json& task = config.at("task");
  if (!task.is_string()) BadConfig("task: expected a string");
  cell.task = task.get<std::string>();
  if (const std::string why = schema.TaskError(cell.task); !why.empty()) BadConfig("task: " + why);
  const nlohmann::json& seed = config.at("seed");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<int64_t>() >= 0))
    BadConfig(fmt::format("seed: expected a non-negative int, got {}", seed.dump()));
  cell.seed = seed.get<uint64_t>();
  cell.params = ParamsFromJson(config.at("params"), *info);
  cell.budget = BudgetFromJson(config.at("budget"));
  cell.config = CellConfig(cell.method, cell.task, cell.seed, cell.params, cell.budget, info->params);
  cell.id = CellId(cell.config);
  return cell;
}

}  // namespace harness

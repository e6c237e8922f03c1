// Declared parameters: every module states the keys it reads (name, type, default, range, doc), and the
// grid loader checks a grid's dotted keys against these declarations. A module declares its keys through a
// ParamTable (param_table.h), which builds these ParamSpecs from its config struct. Part of harness/api/, the
// only harness headers that envs/ and methods/ may include.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace harness {

enum class ParamType { kBool, kInt, kFloat, kString };

// One scalar parameter value. Ints and floats stay distinct so that canonical JSON is stable.
using ParamValue = std::variant<bool, int64_t, double, std::string>;

// The declaration of one parameter, e.g. {"seq.pose_noise_sigma", kFloat, 0.0, min 0, max 1, ...}.
struct ParamSpec {
  std::string name;                  // dotted key, "<module>.<field>", e.g. "rl.batch_size"
  ParamType type = ParamType::kFloat;
  ParamValue default_value;          // must have the declared type
  std::optional<double> min;         // inclusive lower bound (numeric types only)
  std::optional<double> max;         // inclusive upper bound (numeric types only)
  std::vector<std::string> choices;  // allowed values (string type only); empty means any string
  std::string doc;                   // one line for `psl-harness params`
  // Declared after cells were stored: at its default the key stays out of the cell config, and a stored config
  // without it reads the default, so the cells stored before it keep their ids (harness/README.md, "Cell ids").
  bool added_later = false;
};

// Builders that keep declarations one line each.
ParamSpec FloatParam(std::string name, double def, std::optional<double> min, std::optional<double> max,
                     std::string doc);
ParamSpec IntParam(std::string name, int64_t def, std::optional<double> min, std::optional<double> max,
                   std::string doc);
ParamSpec BoolParam(std::string name, bool def, std::string doc);
ParamSpec ChoiceParam(std::string name, std::string def, std::vector<std::string> choices, std::string doc);
ParamSpec StringParam(std::string name, std::string def, std::string doc);

std::string ParamTypeName(ParamType type);
std::string ParamValueToString(const ParamValue& value);

// The value of `key` as a declared type; throw std::logic_error naming the key when it holds another type.
// AsFloat accepts an int value too.
bool AsBool(const std::string& key, const ParamValue& value);
int64_t AsInt(const std::string& key, const ParamValue& value);
double AsFloat(const std::string& key, const ParamValue& value);
const std::string& AsString(const std::string& key, const ParamValue& value);

// The resolved parameters of one cell: every declared key with its value (defaults filled in).
// Getters throw std::logic_error naming the key when it is missing or of another type.
class ParamSet {
 public:
  ParamSet() = default;
  explicit ParamSet(std::map<std::string, ParamValue> values) : values_(std::move(values)) {}

  bool Has(const std::string& key) const { return values_.count(key) > 0; }
  const ParamValue& Get(const std::string& key) const;  // of any type
  bool GetBool(const std::string& key) const;
  int64_t GetInt(const std::string& key) const;
  double GetFloat(const std::string& key) const;  // accepts int values too
  const std::string& GetString(const std::string& key) const;
  void Set(const std::string& key, ParamValue value) { values_[key] = std::move(value); }
  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  std::map<std::string, ParamValue> values_;
};

}  // namespace harness

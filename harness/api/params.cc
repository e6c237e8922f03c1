#include "harness/api/params.h"

#include <fmt/format.h>

#include <stdexcept>

namespace harness {

ParamSpec FloatParam(std::string name, double def, std::optional<double> min, std::optional<double> max,
                     std::string doc) {
  return {std::move(name), ParamType::kFloat, def, min, max, {}, std::move(doc)};
}

ParamSpec IntParam(std::string name, int64_t def, std::optional<double> min, std::optional<double> max,
                   std::string doc) {
  return {std::move(name), ParamType::kInt, def, min, max, {}, std::move(doc)};
}

ParamSpec BoolParam(std::string name, bool def, std::string doc) {
  return {std::move(name), ParamType::kBool, def, std::nullopt, std::nullopt, {}, std::move(doc)};
}

ParamSpec ChoiceParam(std::string name, std::string def, std::vector<std::string> choices, std::string doc) {
  return {std::move(name), ParamType::kString, std::move(def), std::nullopt, std::nullopt, std::move(choices),
          std::move(doc)};
}

ParamSpec StringParam(std::string name, std::string def, std::string doc) {
  return {std::move(name), ParamType::kString, std::move(def), std::nullopt, std::nullopt, {}, std::move(doc)};
}

std::string ParamTypeName(ParamType type) {
  switch (type) {
    case ParamType::kBool: return "bool";
    case ParamType::kInt: return "int";
    case ParamType::kFloat: return "float";
    case ParamType::kString: return "string";
  }
  return "?";
}

std::string ParamValueToString(const ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return fmt::format("{}", d); }
    std::string operator()(const std::string& s) const { return s; }
  };
  return std::visit(Visitor{}, value);
}

namespace {
[[noreturn]] void WrongType(const std::string& key, const char* wanted, const ParamValue& v) {
  throw std::logic_error(fmt::format("parameter '{}' is not a {} (value: {})", key, wanted, ParamValueToString(v)));
}
}  // namespace

bool AsBool(const std::string& key, const ParamValue& v) {
  if (auto* b = std::get_if<bool>(&v)) return *b;
  WrongType(key, "bool", v);
}

int64_t AsInt(const std::string& key, const ParamValue& v) {
  if (auto* i = std::get_if<int64_t>(&v)) return *i;
  WrongType(key, "int", v);
}

double AsFloat(const std::string& key, const ParamValue& v) {
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
  WrongType(key, "float", v);
}

const std::string& AsString(const std::string& key, const ParamValue& v) {
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  WrongType(key, "string", v);
}

const ParamValue& ParamSet::Get(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error(fmt::format("parameter '{}' is not declared for this cell", key));
  return it->second;
}

bool ParamSet::GetBool(const std::string& key) const { return AsBool(key, Get(key)); }
int64_t ParamSet::GetInt(const std::string& key) const { return AsInt(key, Get(key)); }
double ParamSet::GetFloat(const std::string& key) const { return AsFloat(key, Get(key)); }
const std::string& ParamSet::GetString(const std::string& key) const { return AsString(key, Get(key)); }

}  // namespace harness

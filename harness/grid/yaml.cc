#include "harness/grid/yaml.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "harness/api/errors.h"

namespace harness::grid_yaml {

YAML::Node ParseText(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw UsageError(fmt::format("{}:{}:{}: YAML syntax error: {}", file, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(fmt::format("{}: cannot read file", path));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int LineOf(const YAML::Node& node, const YAML::Node& fallback) {
  // Null values carry the mark of whatever follows them, so the key's line is the better answer.
  if (node.IsDefined() && !node.IsNull() && node.Mark().line >= 0) return node.Mark().line + 1;
  if (fallback.IsDefined() && fallback.Mark().line >= 0) return fallback.Mark().line + 1;
  if (node.IsDefined() && node.Mark().line >= 0) return node.Mark().line + 1;
  return 1;
}

void Fail(const std::string& file, int line, const std::string& key, const std::string& message) {
  if (key.empty()) throw UsageError(fmt::format("{}:{}: {}", file, line, message));
  throw UsageError(fmt::format("{}:{}: {}: {}", file, line, key, message));
}

void Fail(const std::string& file, const YAML::Node& at, const std::string& key, const std::string& message) {
  Fail(file, LineOf(at), key, message);
}

namespace {

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

}  // namespace

std::string Nearest(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::numeric_limits<size_t>::max();
  for (const std::string& candidate : candidates) {
    size_t d = EditDistance(name, candidate);
    if (d < best_distance) best_distance = d, best = candidate;
  }
  // A typo changes a few characters; anything further away is a different name, not a misspelling.
  size_t allowed = std::max<size_t>(2, name.size() / 3);
  return best_distance <= allowed ? best : "";
}

std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  std::string nearest = Nearest(name, candidates);
  return nearest.empty() ? "" : fmt::format(" (did you mean '{}'?)", nearest);
}

std::string TypeWithArticle(ParamType type) {
  return (type == ParamType::kInt ? "an " : "a ") + ParamTypeName(type);
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

namespace {

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Null: return "empty";
    default: return fmt::format("'{}'", node.Scalar());
  }
}

bool IsQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::optional<int64_t> ParseInt(const std::string& text) {
  static const std::regex kInt("[-+]?[0-9]+");
  if (!std::regex_match(text, kInt)) return std::nullopt;
  const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
  int64_t value = 0;
  auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<double> ParseFloat(const std::string& text) {
  // Decimal spellings only: 0.1, .1, 1e-1, -2, +3.5 (no hex, inf or nan).
  static const std::regex kFloat("[-+]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?");
  if (!std::regex_match(text, kFloat)) return std::nullopt;
  const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
  double value = 0;
  auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

ParamValue ConvertByType(const YAML::Node& node, const ParamSpec& spec, const std::string& file,
                         const std::string& key, const YAML::Node& key_node) {
  int line = LineOf(node, key_node);
  if (!node.IsScalar()) Fail(file, line, key, fmt::format("expected {}, got {}", TypeWithArticle(spec.type), Describe(node)));
  const std::string& text = node.Scalar();
  switch (spec.type) {
    case ParamType::kBool: {
      if (IsQuoted(node)) Fail(file, line, key, fmt::format("expected a bool, got the quoted string \"{}\" (write true or false unquoted)", text));
      if (text == "true" || text == "True" || text == "TRUE") return true;
      if (text == "false" || text == "False" || text == "FALSE") return false;
      Fail(file, line, key, fmt::format("expected a bool (true or false), got '{}'", text));
    }
    case ParamType::kInt: {
      if (IsQuoted(node)) Fail(file, line, key, fmt::format("expected an int, got the quoted string \"{}\"", text));
      if (auto i = ParseInt(text)) return *i;
      if (ParseFloat(text)) Fail(file, line, key, fmt::format("expected an int, got the float {}", text));
      Fail(file, line, key, fmt::format("expected an int, got '{}'", text));
    }
    case ParamType::kFloat: {
      if (IsQuoted(node)) Fail(file, line, key, fmt::format("expected a float, got the quoted string \"{}\"", text));
      if (auto d = ParseFloat(text)) return *d;
      Fail(file, line, key, fmt::format("expected a float, got '{}'", text));
    }
    case ParamType::kString: return text;
  }
  Fail(file, line, key, "unknown parameter type");
}

std::string FormatBound(double bound) { return fmt::format("{}", bound); }

}  // namespace

std::string CheckBounds(const ParamSpec& spec, const ParamValue& value) {
  std::optional<double> number;
  if (auto* i = std::get_if<int64_t>(&value)) number = static_cast<double>(*i);
  if (auto* d = std::get_if<double>(&value)) number = *d;
  if (number) {
    std::string shown = ParamValueToString(value);
    if (spec.min && *number < *spec.min)
      return spec.max ? fmt::format("{} is out of range [{}, {}]", shown, FormatBound(*spec.min), FormatBound(*spec.max))
                      : fmt::format("{} is below the minimum {}", shown, FormatBound(*spec.min));
    if (spec.max && *number > *spec.max)
      return spec.min ? fmt::format("{} is out of range [{}, {}]", shown, FormatBound(*spec.min), FormatBound(*spec.max))
                      : fmt::format("{} is above the maximum {}", shown, FormatBound(*spec.max));
  }
  if (auto* s = std::get_if<std::string>(&value); s && !spec.choices.empty() &&
      std::find(spec.choices.begin(), spec.choices.end(), *s) == spec.choices.end()) {
    return fmt::format("'{}' is not one of {}{}", *s, JoinNames(spec.choices), DidYouMean(*s, spec.choices));
  }
  return "";
}

ParamValue ConvertScalar(const YAML::Node& node, const ParamSpec& spec, const std::string& file,
                         const std::string& key, const YAML::Node& key_node) {
  if (!node.IsDefined() || node.IsNull()) Fail(file, LineOf(node, key_node), key, "missing value");
  ParamValue value = ConvertByType(node, spec, file, key, key_node);
  std::string problem = CheckBounds(spec, value);
  if (!problem.empty()) Fail(file, LineOf(node, key_node), key, problem);
  return value;
}

std::string ScalarText(const YAML::Node& node, const std::string& file, const std::string& key,
                       const YAML::Node& key_node) {
  if (!node.IsDefined() || node.IsNull()) Fail(file, LineOf(node, key_node), key, "missing value");
  if (!node.IsScalar()) Fail(file, LineOf(node, key_node), key, fmt::format("expected a name, got {}", Describe(node)));
  return node.Scalar();
}

}  // namespace harness::grid_yaml

// YAML helpers for the grid and budgets loaders: one error format ("FILE:LINE: KEY: what is wrong"),
// strict scalar conversion to a declared ParamSpec type, and "did you mean" suggestions.
// Internal to the grid module (yaml-cpp stays out of the public headers).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "harness/api/params.h"

namespace harness::grid_yaml {

// Parses `text`; a syntax error becomes UsageError "FILE:LINE:COL: YAML syntax error: ...".
YAML::Node ParseText(const std::string& text, const std::string& file);
// Reads a whole file; a missing file is a UsageError naming it.
std::string ReadFile(const std::string& path);

// 1-based line of `node`, or of `fallback` when `node` has no position (null values, missing nodes).
int LineOf(const YAML::Node& node, const YAML::Node& fallback = YAML::Node());

// Throws UsageError "FILE:LINE: KEY: message" (KEY omitted when empty).
[[noreturn]] void Fail(const std::string& file, int line, const std::string& key, const std::string& message);
[[noreturn]] void Fail(const std::string& file, const YAML::Node& at, const std::string& key,
                       const std::string& message);

// The candidate closest to `name` by edit distance, or "" when none is close enough to be a likely typo.
std::string Nearest(const std::string& name, const std::vector<std::string>& candidates);
// " (did you mean 'X'?)" for the nearest candidate, or "".
std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates);
// "a bool", "an int", "a float", "a string"
std::string TypeWithArticle(ParamType type);
// "a, b, c"
std::string JoinNames(const std::vector<std::string>& names);

// Converts a scalar node to `spec.type`: ints for floats are fine, 1.5 for an int, quoted "true" for a bool,
// quoted numbers, maps, lists and nulls are errors. Also checks range and choices. Throws via Fail with `key`.
ParamValue ConvertScalar(const YAML::Node& node, const ParamSpec& spec, const std::string& file,
                         const std::string& key, const YAML::Node& key_node = YAML::Node());

// Text of a string-valued scalar (method, task, budget name); anything else fails.
std::string ScalarText(const YAML::Node& node, const std::string& file, const std::string& key,
                       const YAML::Node& key_node = YAML::Node());

// "" when `value` satisfies the range and choices of `spec`, else what is wrong ("1.5 is above the maximum 1").
std::string CheckBounds(const ParamSpec& spec, const ParamValue& value);

}  // namespace harness::grid_yaml

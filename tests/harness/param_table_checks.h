// The checks every ParamTable gets in its module's tests (harness/README.md, "Declaring parameters"):
// every field of the config struct is declared once, reading the declared defaults gives the struct's defaults,
// and the specs the module registers are the table's own.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "harness/api/param_table.h"

namespace test_params {

// The ParamSet a cell gets when a grid sets none of `specs`: every key at its default.
inline harness::ParamSet Defaults(const std::vector<harness::ParamSpec>& specs) {
  std::map<std::string, harness::ParamValue> values;
  for (const harness::ParamSpec& s : specs) values[s.name] = s.default_value;
  return harness::ParamSet(values);
}

// The specs of `specs` whose key starts with `prefix` (one module's share of a method's parameters).
inline std::vector<harness::ParamSpec> WithPrefix(const std::vector<harness::ParamSpec>& specs,
                                                  const std::string& prefix) {
  std::vector<harness::ParamSpec> out;
  for (const harness::ParamSpec& s : specs)
    if (s.name.rfind(prefix, 0) == 0) out.push_back(s);
  return out;
}

// `registered`: the specs the module hands to the method registry (e.g. methods::rl::RlParamSpecs()).
// `undeclared_fields`: fields of Config that are on purpose no parameter (methods::Budget::name).
template <class Config>
void ExpectDeclaredOnce(const harness::ParamTable<Config>& table, const std::vector<harness::ParamSpec>& registered,
                        std::size_t undeclared_fields = 0) {
  EXPECT_EQ(table.size() + undeclared_fields, harness::AggregateFieldCount<Config>())
      << "a field of the config struct has no declaration in its ParamTable (or one too many)";
  const std::vector<harness::ParamSpec> specs = table.Specs();
  std::set<std::string> names;
  for (const harness::ParamSpec& s : specs) EXPECT_TRUE(names.insert(s.name).second) << s.name << " twice";
  EXPECT_TRUE(table.Read(Defaults(specs)) == Config{}) << "reading the declared defaults differs from Config{}";
  EXPECT_TRUE(table.Read(table.Values(Config{})) == Config{});
  ASSERT_EQ(registered.size(), specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(registered[i].name, specs[i].name);
    EXPECT_EQ(registered[i].default_value, specs[i].default_value) << specs[i].name;
  }
}

}  // namespace test_params

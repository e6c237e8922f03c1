// The structure of a grid file, before any key or value is checked against methods, tasks or budgets:
// which keys are axes, which vary together, which are fixed, per-method overrides and exclusions, each with
// the YAML node it came from (for "FILE:LINE: KEY" messages). Internal to the grid module.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace harness::grid_spec {

// One key as written in the file.
struct Entry {
  std::string key;       // e.g. "seq.pose_noise_sigma", "method", "train_episodes"
  std::string path;      // where, for messages: "grid.seq.pose_noise_sigma", "methods.psl.rl.batch_size"
  YAML::Node key_node;   // for the line of the key
  YAML::Node value;      // a scalar (fixed, overrides) or a non-empty sequence (axes)
};

// One factor of the cartesian product: a single `grid:` axis, or a `zip:` group whose axes have equal length
// and advance together.
struct Factor {
  std::vector<Entry> axes;
  size_t size() const { return axes.front().value.size(); }
};

// How seeds are chosen when `seed` is not a list: `seed: budget` (or no seed at all) means budget.seeds seeds
// 0..n-1; `seed: {count: N, start: S}` means S..S+N-1.
struct SeedRule {
  enum class Kind { kList, kBudget, kCount } kind = Kind::kBudget;  // kList: seed is an ordinary axis or fixed
  int64_t count = 0;
  int64_t start = 0;
};

// One `exclude:` entry: a combination is skipped when every term matches (a term lists one or more values).
struct Exclude {
  YAML::Node node;
  std::string path;               // "exclude[2]"
  std::vector<Entry> terms;       // value: a scalar or a non-empty sequence
};

// Overrides for the cells of one method.
struct MethodOverrides {
  std::string method;
  YAML::Node key_node;
  std::vector<Entry> entries;
};

struct GridSpec {
  std::string file;
  std::string name;
  std::string description;
  std::optional<Entry> budget;               // `budget: quick`
  std::vector<Factor> factors;               // grid axes in file order, then zip groups
  SeedRule seed_rule;
  std::optional<Entry> seed_entry;           // the `grid.seed` entry when it is `budget` or {count: ...}
  std::vector<Entry> fixed;
  std::vector<MethodOverrides> per_method;
  std::vector<Exclude> excludes;
  YAML::Node root;
};

// Parses the structure of a grid file (syntax, top-level keys, shapes of sections, duplicated or conflicting
// keys). Throws UsageError "FILE:LINE: KEY: what is wrong".
GridSpec ParseGridSpec(const std::string& yaml_text, const std::string& file);

// All axis entries, in factor order.
std::vector<const Entry*> AxisEntries(const GridSpec& spec);

}  // namespace harness::grid_spec

#include "harness/grid/spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <regex>

#include "harness/grid/yaml.h"

namespace harness::grid_spec {

namespace {

using grid_yaml::Fail;
using grid_yaml::LineOf;

const std::vector<std::string> kTopKeys = {"name", "description", "budget", "grid", "zip", "exclude", "fixed", "methods"};

// The entries of a map node, with duplicated or non-scalar keys rejected.
std::vector<Entry> MapEntries(const YAML::Node& map, const std::string& prefix, const std::string& file) {
  std::vector<Entry> out;
  std::map<std::string, int> seen;  // key -> line
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar().empty())
      Fail(file, it->first, prefix, "keys must be plain names");
    std::string key = it->first.Scalar();
    std::string path = prefix.empty() ? key : prefix + "." + key;
    if (auto prev = seen.find(key); prev != seen.end())
      Fail(file, it->first, path, fmt::format("duplicated key (first at line {})", prev->second));
    seen[key] = LineOf(it->first);
    out.push_back({key, path, it->first, it->second});
  }
  return out;
}

void RequireMap(const YAML::Node& node, const YAML::Node& key_node, const std::string& file, const std::string& path,
                const std::string& what) {
  if (!node.IsMap()) Fail(file, LineOf(node, key_node), path, what);
}

// A nested map under a parameter-like key is a common mistake (`seq: {pose_noise_sigma: ...}`).
void RejectNestedMap(const Entry& e, const std::string& file) {
  if (e.value.IsMap() && e.key != "seed")
    Fail(file, e.key_node, e.path,
         fmt::format("nested maps are not supported; write dotted keys such as '{}.<field>'", e.key));
}

void RequireAxisList(const Entry& e, const std::string& file) {
  RejectNestedMap(e, file);
  if (!e.value.IsSequence())
    Fail(file, LineOf(e.value, e.key_node), e.path, "an axis must be a list of values (put a single value under fixed:)");
  if (e.value.size() == 0) Fail(file, LineOf(e.value, e.key_node), e.path, "empty axis (an axis needs at least one value)");
}

// `seed: budget` or `seed: {count: N, start: S}`; anything else is left to the list rules.
bool ParseSeedRule(const Entry& e, const std::string& file, SeedRule* rule) {
  if (e.value.IsScalar() && e.value.Scalar() == "budget" && e.value.Tag() != "!") {
    rule->kind = SeedRule::Kind::kBudget;
    return true;
  }
  if (!e.value.IsMap()) return false;
  rule->kind = SeedRule::Kind::kCount;
  bool has_count = false;
  for (const Entry& field : MapEntries(e.value, e.path, file)) {
    static const auto kSeedSpecFields = std::vector<std::string>{"count", "start"};
    if (field.key != "count" && field.key != "start")
      Fail(file, field.key_node, field.path,
           "unknown seed option" + grid_yaml::DidYouMean(field.key, kSeedSpecFields) + "; use {count: N, start: S}");
    int64_t min = field.key == "count" ? 1 : 0;
    auto spec = harness::IntParam(field.key, 0, static_cast<double>(min), field.key == "count" ? 1000 : std::optional<double>(), "");
    int64_t v = std::get<int64_t>(grid_yaml::ConvertScalar(field.value, spec, file, field.path, field.key_node));
    (field.key == "count" ? rule->count : rule->start) = v;
    has_count |= field.key == "count";
  }
  if (!has_count) Fail(file, e.key_node, e.path, "seed: {count: N} needs a count");
  return true;
}

void ParseGridSection(const Entry& section, const std::string& file, GridSpec* spec) {
  RequireMap(section.value, section.key_node, file, "grid", "expected a map of axis -> list of values");
  for (Entry& e : MapEntries(section.value, "grid", file)) {
    if (e.key == "seed" && ParseSeedRule(e, file, &spec->seed_rule)) {
      spec->seed_entry = e;
      continue;
    }
    RequireAxisList(e, file);
    spec->factors.push_back({{e}});
  }
}

void ParseZipGroup(const YAML::Node& group, const YAML::Node& key_node, const std::string& path,
                   const std::string& file, GridSpec* spec) {
  RequireMap(group, key_node, file, path, "a zip group is a map of key -> list, all lists of equal length");
  Factor factor;
  for (Entry& e : MapEntries(group, path, file)) {
    RequireAxisList(e, file);
    if (!factor.axes.empty() && e.value.size() != factor.size())
      Fail(file, e.key_node, e.path,
           fmt::format("has {} values but {} has {} (zipped lists must have equal length)", e.value.size(),
                       factor.axes.front().key, factor.size()));
    factor.axes.push_back(e);
  }
  if (factor.axes.empty()) Fail(file, LineOf(group, key_node), path, "empty zip group");
  spec->factors.push_back(factor);
}

void ParseZipSection(const Entry& section, const std::string& file, GridSpec* spec) {
  if (section.value.IsSequence()) {
    for (size_t i = 0; i < section.value.size(); ++i)
      ParseZipGroup(section.value[i], section.key_node, fmt::format("zip[{}]", i), file, spec);
  } else {
    ParseZipGroup(section.value, section.key_node, "zip", file, spec);
  }
}

void RequireScalarValue(const Entry& e, const std::string& file) {
  RejectNestedMap(e, file);
  if (e.value.IsSequence())
    Fail(file, e.value, e.path, "a fixed value must be a single value (put lists under grid:)");
}

void ParseFixedSection(const Entry& section, const std::string& file, GridSpec* spec) {
  RequireMap(section.value, section.key_node, file, "fixed", "expected a map of key -> value");
  for (Entry& e : MapEntries(section.value, "fixed", file)) {
    RequireScalarValue(e, file);
    spec->fixed.push_back(e);
  }
}

void ParseMethodsSection(const Entry& section, const std::string& file, GridSpec* spec) {
  RequireMap(section.value, section.key_node, file, "methods", "expected a map of method name -> overrides");
  for (Entry& m : MapEntries(section.value, "methods", file)) {
    RequireMap(m.value, m.key_node, file, m.path, "expected a map of key -> value for this method's cells");
    MethodOverrides overrides{m.key, m.key_node, {}};
    for (Entry& e : MapEntries(m.value, m.path, file)) {
      if (e.key == "method" || e.key == "task" || e.key == "seed")
        Fail(file, e.key_node, e.path, "per-method overrides set parameters and budget keys only");
      RequireScalarValue(e, file);
      overrides.entries.push_back(e);
    }
    spec->per_method.push_back(overrides);
  }
}

void ParseExcludeSection(const Entry& section, const std::string& file, GridSpec* spec) {
  if (!section.value.IsSequence())
    Fail(file, LineOf(section.value, section.key_node), "exclude", "expected a list of combinations ({key: value, ...})");
  for (size_t i = 0; i < section.value.size(); ++i) {
    YAML::Node item = section.value[i];
    std::string path = fmt::format("exclude[{}]", i);
    RequireMap(item, section.key_node, file, path, "expected a map of axis -> value or list of values");
    Exclude exclude{item, path, MapEntries(item, path, file)};
    if (exclude.terms.empty()) Fail(file, LineOf(item, section.key_node), path, "empty exclude entry would skip every cell");
    for (const Entry& term : exclude.terms) {
      RejectNestedMap(term, file);
      if (term.value.IsSequence() && term.value.size() == 0) Fail(file, term.key_node, term.path, "empty list");
    }
    spec->excludes.push_back(exclude);
  }
}

void ParseNameAndDescription(const std::vector<Entry>& top, const std::string& file, GridSpec* spec) {
  bool has_name = false;
  for (const Entry& e : top) {
    if (e.key == "name") {
      spec->name = grid_yaml::ScalarText(e.value, file, "name", e.key_node);
      static const std::regex kName("[A-Za-z0-9_.-]+");
      if (!std::regex_match(spec->name, kName))
        Fail(file, e.value, "name", fmt::format("'{}' is not a valid grid name (letters, digits, '_', '.', '-')", spec->name));
      has_name = true;
    } else if (e.key == "description") {
      spec->description = grid_yaml::ScalarText(e.value, file, "description", e.key_node);
    } else if (e.key == "budget") {
      spec->budget = e;
    }
  }
  if (!has_name) Fail(file, 1, "name", "missing (every grid needs a name; results are stored under it)");
}

// A key may be written in one place only: an axis, a zip group, or fixed.
void CheckKeysAreUnique(const std::string& file, GridSpec* spec) {
  std::map<std::string, const Entry*> owner;
  auto claim = [&](const Entry& e) {
    auto [it, fresh] = owner.emplace(e.key, &e);
    if (!fresh)
      Fail(file, e.key_node, e.path,
           fmt::format("also set as {} at line {} (a key is either an axis, zipped or fixed)", it->second->path,
                       LineOf(it->second->key_node)));
  };
  if (spec->seed_entry) claim(*spec->seed_entry);
  for (const Factor& f : spec->factors)
    for (const Entry& e : f.axes) claim(e);
  for (const Entry& e : spec->fixed) claim(e);
  // A per-method override of an axis would silently hide the axis for that method.
  for (const MethodOverrides& m : spec->per_method)
    for (const Entry& e : m.entries)
      if (auto it = owner.find(e.key); it != owner.end() && it->second->path.rfind("fixed.", 0) != 0)
        Fail(file, e.key_node, e.path,
             fmt::format("is also the axis {} (line {}); an override cannot fix an axis", it->second->path,
                         LineOf(it->second->key_node)));
}

}  // namespace

GridSpec ParseGridSpec(const std::string& yaml_text, const std::string& file) {
  GridSpec spec;
  spec.file = file;
  spec.root = grid_yaml::ParseText(yaml_text, file);
  if (!spec.root.IsMap()) Fail(file, spec.root, "", "a grid file is a map with at least name, grid or fixed");
  std::vector<Entry> top = MapEntries(spec.root, "", file);
  for (const Entry& e : top)
    if (std::find(kTopKeys.begin(), kTopKeys.end(), e.key) == kTopKeys.end())
      Fail(file, e.key_node, e.key,
           "unknown top-level key" + grid_yaml::DidYouMean(e.key, kTopKeys) + "; allowed: " + grid_yaml::JoinNames(kTopKeys));
  ParseNameAndDescription(top, file, &spec);
  for (const Entry& e : top) {
    if (e.key == "grid") ParseGridSection(e, file, &spec);
    if (e.key == "zip") ParseZipSection(e, file, &spec);
    if (e.key == "fixed") ParseFixedSection(e, file, &spec);
    if (e.key == "methods") ParseMethodsSection(e, file, &spec);
    if (e.key == "exclude") ParseExcludeSection(e, file, &spec);
  }
  bool seed_listed = false;
  for (const Factor& f : spec.factors)
    for (const Entry& e : f.axes) seed_listed |= e.key == "seed";
  for (const Entry& e : spec.fixed) seed_listed |= e.key == "seed";
  if (seed_listed) spec.seed_rule.kind = SeedRule::Kind::kList;
  CheckKeysAreUnique(file, &spec);
  return spec;
}

std::vector<const Entry*> AxisEntries(const GridSpec& spec) {
  std::vector<const Entry*> out;
  for (const Factor& f : spec.factors)
    for (const Entry& e : f.axes) out.push_back(&e);
  return out;
}

}  // namespace harness::grid_spec

// Grid loading: the structure comes from grid_spec, then every key and value is checked against the schema
// (methods, their declared parameters, tasks, budget keys), and the cartesian product of the factors is
// expanded into resolved cells with canonical configs and ids.
#include "harness/grid/grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "envs/registry.h"
#include "harness/api/errors.h"
#include "harness/grid/spec.h"
#include "harness/grid/yaml.h"

namespace harness {

const methods::MethodInfo* GridSchema::FindMethod(const std::string& name) const {
  for (const methods::MethodInfo& m : methods)
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<std::string> GridSchema::MethodNames() const {
  std::vector<std::string> names;
  for (const methods::MethodInfo& m : methods) names.push_back(m.name);
  return names;
}

std::string GridSchema::TaskError(const std::string& name) const {
  const std::string base = name.substr(0, name.find('@'));
  if (std::find(tasks.begin(), tasks.end(), base) == tasks.end())
    return fmt::format("unknown task '{}'{}", base, grid_yaml::DidYouMean(base, tasks));
  if (base == name) return "";
  if (!task_options) return fmt::format("unknown task '{}' (task options after '@' are not known here)", name);
  return task_options(name);
}

GridSchema RegistrySchema() { return {methods::Methods(), envs::TaskNames(), envs::TaskOptionError}; }

namespace {

using grid_spec::Entry;
using grid_yaml::Fail;
using grid_yaml::LineOf;

const ParamSpec* FindParam(const methods::MethodInfo& method, const std::string& key) {
  for (const ParamSpec& p : method.params)
    if (p.name == key) return &p;
  return nullptr;
}

const ParamSpec& SeedSpec() {
  static const ParamSpec spec = IntParam("seed", 0, 0, std::nullopt, "cell seed");
  return spec;
}

// The elements of a list node, or the node itself when it is a single value.
std::vector<YAML::Node> ListOrScalar(const YAML::Node& node) {
  if (!node.IsSequence()) return {node};
  std::vector<YAML::Node> out;
  for (const YAML::Node& v : node) out.push_back(v);
  return out;
}

enum class KeyKind { kMethod, kTask, kSeed, kBudget, kParam };

// Everything the checks and the expansion need to know about one grid.
class GridBuilder {
 public:
  GridBuilder(const grid_spec::GridSpec& spec, const GridSchema& schema, const BudgetPresets& budgets,
              const std::optional<std::string>& budget_override)
      : spec_(spec), schema_(schema), budgets_(budgets), override_(budget_override), file_(spec.file) {}

  Grid Build();

 private:
  // Checks (in this order: the rest depends on which methods the grid uses).
  void CollectMethodsAndTasks();
  void CheckPerMethodNames();
  KeyKind Classify(const Entry& e, const methods::MethodInfo* only_method) const;
  void CheckAxes();
  void CheckFixed();
  void CheckExcludes();
  void ResolveBudget();
  // Expansion.
  // One point of the product: the axis values chosen, and the method, task and seed they (or fixed:) set.
  struct Combination {
    std::vector<std::pair<const Entry*, YAML::Node>> axis_settings;
    std::map<std::string, ParamValue> values;  // axis key -> canonical value (plus "seed"), for exclude:
    std::string method;
    std::string task;
    std::optional<uint64_t> listed_seed;       // from a seed list or fixed.seed
  };
  std::vector<std::vector<size_t>> Combinations() const;
  Combination At(const std::vector<size_t>& combo) const;
  void Resolve(const Combination& c, const methods::MethodInfo& info, ParamSet* params, methods::Budget* budget) const;
  std::vector<uint64_t> SeedsFor(const Combination& c, const methods::Budget& budget) const;
  void AddCells(const std::vector<size_t>& combo, Grid* grid, std::set<std::string>* ids) const;
  void CheckCell(const Combination& c, const methods::MethodInfo& info, const ParamSet& params) const;
  bool Excluded(const std::map<std::string, ParamValue>& values) const;

  ParamValue Canonical(const Entry& e, const YAML::Node& value) const;
  std::vector<const methods::MethodInfo*> Declaring(const std::string& key) const;

  const grid_spec::GridSpec& spec_;
  const GridSchema& schema_;
  const BudgetPresets& budgets_;
  std::optional<std::string> override_;
  std::string file_;

  std::vector<const methods::MethodInfo*> methods_;  // methods the grid uses, first-mention order
  std::map<std::string, KeyKind> kinds_;             // key -> kind, for every key the grid names
  methods::Budget preset_;                           // the chosen preset
  bool keep_grid_budget_keys_ = true;                // false when --budget names another preset than the grid's
  std::string budget_name_;
};

std::vector<const methods::MethodInfo*> GridBuilder::Declaring(const std::string& key) const {
  std::vector<const methods::MethodInfo*> out;
  for (const methods::MethodInfo* m : methods_)
    if (FindParam(*m, key)) out.push_back(m);
  return out;
}

void GridBuilder::CollectMethodsAndTasks() {
  bool has_task = false;
  auto visit_value = [&](const Entry& e, const YAML::Node& value) {
    std::string name = grid_yaml::ScalarText(value, file_, e.path, e.key_node);
    if (e.key == "task") {
      has_task = true;
      if (const std::string why = schema_.TaskError(name); !why.empty())
        Fail(file_, LineOf(value, e.key_node), e.path, why);
      return;
    }
    const methods::MethodInfo* info = schema_.FindMethod(name);
    if (!info)
      Fail(file_, LineOf(value, e.key_node), e.path,
           fmt::format("unknown method '{}'{}; registered: {}", name, grid_yaml::DidYouMean(name, schema_.MethodNames()),
                       grid_yaml::JoinNames(schema_.MethodNames())));
    if (std::find(methods_.begin(), methods_.end(), info) == methods_.end()) methods_.push_back(info);
  };
  auto visit = [&](const Entry& e) {
    if (e.key != "method" && e.key != "task") return;
    if (e.value.IsSequence()) {
      for (const YAML::Node& v : e.value) visit_value(e, v);
    } else {
      visit_value(e, e.value);
    }
  };
  for (const Entry* e : grid_spec::AxisEntries(spec_)) visit(*e);
  for (const Entry& e : spec_.fixed) visit(e);
  if (methods_.empty()) Fail(file_, 1, "method", "missing: list methods under grid: (or zip:) or set fixed.method");
  if (!has_task) Fail(file_, 1, "task", "missing: list tasks under grid: (or zip:) or set fixed.task");
}

void GridBuilder::CheckPerMethodNames() {
  std::vector<std::string> here;
  for (const methods::MethodInfo* m : methods_) here.push_back(m->name);
  for (const grid_spec::MethodOverrides& m : spec_.per_method) {
    if (std::find(here.begin(), here.end(), m.method) != here.end()) continue;
    std::string why = schema_.FindMethod(m.method) ? "is not a method of this grid" : "unknown method";
    Fail(file_, m.key_node, "methods." + m.method,
         fmt::format("{}{}; methods here: {}", why, grid_yaml::DidYouMean(m.method, here), grid_yaml::JoinNames(here)));
  }
}

KeyKind GridBuilder::Classify(const Entry& e, const methods::MethodInfo* only_method) const {
  if (e.key == "method") return KeyKind::kMethod;
  if (e.key == "task") return KeyKind::kTask;
  if (e.key == "seed") return KeyKind::kSeed;
  if (FindBudgetKey(e.key)) return KeyKind::kBudget;
  std::vector<const methods::MethodInfo*> scope = only_method ? std::vector{only_method} : methods_;
  for (const methods::MethodInfo* m : scope)
    if (FindParam(*m, e.key)) return KeyKind::kParam;
  // Not declared where it is used: suggest the nearest key that would be valid here.
  std::vector<std::string> candidates = {"method", "task", "seed"};
  if (only_method) candidates.clear();
  for (const std::string& k : BudgetKeyNames()) candidates.push_back(k);
  for (const methods::MethodInfo* m : scope)
    for (const ParamSpec& p : m->params) candidates.push_back(p.name);
  std::vector<std::string> elsewhere;
  for (const methods::MethodInfo& m : schema_.methods)
    if (FindParam(m, e.key)) elsewhere.push_back(m.name);
  if (only_method && !elsewhere.empty())
    Fail(file_, e.key_node, e.path, fmt::format("method '{}' does not declare this parameter (declared by {}){}",
                                                only_method->name, grid_yaml::JoinNames(elsewhere),
                                                grid_yaml::DidYouMean(e.key, candidates)));
  if (!elsewhere.empty())
    Fail(file_, e.key_node, e.path,
         fmt::format("declared only by {}, which this grid does not run; no cell would use it",
                     grid_yaml::JoinNames(elsewhere)));
  std::string what = e.key.find('.') == std::string::npos ? "unknown key" : "unknown parameter";
  if (only_method) what += fmt::format(" of method '{}'", only_method->name);
  Fail(file_, e.key_node, e.path, what + grid_yaml::DidYouMean(e.key, candidates));
}

// The value an axis or exclude term compares by: converted with the first declaring method's spec, after
// checking it against every declaring method of the grid (so a bad value fails even if it is excluded later).
ParamValue GridBuilder::Canonical(const Entry& e, const YAML::Node& value) const {
  switch (kinds_.at(e.key)) {
    case KeyKind::kMethod:
    case KeyKind::kTask: return grid_yaml::ScalarText(value, file_, e.path, e.key_node);
    case KeyKind::kSeed: return grid_yaml::ConvertScalar(value, SeedSpec(), file_, e.path, e.key_node);
    case KeyKind::kBudget: return grid_yaml::ConvertScalar(value, *FindBudgetKey(e.key), file_, e.path, e.key_node);
    case KeyKind::kParam: break;
  }
  std::optional<ParamValue> first;
  for (const methods::MethodInfo* m : Declaring(e.key)) {
    ParamValue v = grid_yaml::ConvertScalar(value, *FindParam(*m, e.key), file_, e.path, e.key_node);
    if (!first) first = v;
  }
  return *first;
}

void GridBuilder::CheckAxes() {
  for (const grid_spec::Factor& f : spec_.factors) {
    // One row per position: the canonical values of every key of the factor (one key for a plain axis, several
    // for a zip group). A repeated row would make equal cells; in a zip group one key may repeat a value as
    // long as the rows differ (zip: {rl.lr: [1e-4, 1e-4], rl.tau: [0.01, 0.005]}).
    std::vector<std::vector<ParamValue>> rows(f.size());
    for (const Entry& e : f.axes) {
      KeyKind kind = Classify(e, nullptr);
      if (kind == KeyKind::kBudget)
        Fail(file_, e.key_node, e.path, "a budget key cannot be an axis; set it under fixed: or per method");
      kinds_[e.key] = kind;
      for (size_t i = 0; i < e.value.size() && i < rows.size(); ++i) rows[i].push_back(Canonical(e, e.value[i]));
    }
    const Entry& first = f.axes.front();
    for (size_t i = 0; i < rows.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (rows[i] == rows[j]) {
          const int line_i = LineOf(first.value[i], first.key_node), line_j = LineOf(first.value[j], first.key_node);
          const std::string what = f.axes.size() == 1 ? fmt::format("duplicated value {}", ParamValueToString(rows[i][0]))
                                                      : fmt::format("zip position {} repeats position {}", i + 1, j + 1);
          Fail(file_, line_i, first.path, fmt::format("{} (also at line {})", what, line_j));
        }
  }
  kinds_["seed"] = KeyKind::kSeed;  // also when seeds come from the budget (exclude terms may name them)
}

void GridBuilder::CheckFixed() {
  for (const Entry& e : spec_.fixed) {
    kinds_[e.key] = Classify(e, nullptr);
    Canonical(e, e.value);
  }
  for (const grid_spec::MethodOverrides& m : spec_.per_method) {
    const methods::MethodInfo* info = schema_.FindMethod(m.method);
    for (const Entry& e : m.entries) {
      KeyKind kind = Classify(e, info);
      if (kind == KeyKind::kParam) grid_yaml::ConvertScalar(e.value, *FindParam(*info, e.key), file_, e.path, e.key_node);
      else grid_yaml::ConvertScalar(e.value, *FindBudgetKey(e.key), file_, e.path, e.key_node);
    }
  }
}

void GridBuilder::CheckExcludes() {
  std::map<std::string, const Entry*> axes;
  for (const Entry* e : grid_spec::AxisEntries(spec_)) axes[e->key] = e;
  for (const grid_spec::Exclude& x : spec_.excludes) {
    for (const Entry& term : x.terms) {
      bool rule_seed = term.key == "seed" && spec_.seed_rule.kind != grid_spec::SeedRule::Kind::kList;
      auto axis = axes.find(term.key);
      if (axis == axes.end() && !rule_seed) {
        std::vector<std::string> names;
        for (const auto& [k, e] : axes) names.push_back(k);
        if (spec_.seed_rule.kind != grid_spec::SeedRule::Kind::kList) names.push_back("seed");
        Fail(file_, term.key_node, term.path,
             fmt::format("not an axis of this grid{}; axes: {}", grid_yaml::DidYouMean(term.key, names),
                         grid_yaml::JoinNames(names)));
      }
      for (const YAML::Node& v : ListOrScalar(term.value)) {
        ParamValue value = Canonical(term, v);
        if (rule_seed) continue;  // seeds from budget/count are only known per cell
        std::vector<std::string> allowed;
        bool found = false;
        for (const YAML::Node& a : axis->second->value) {
          ParamValue candidate = Canonical(*axis->second, a);
          found |= candidate == value;
          allowed.push_back(ParamValueToString(candidate));
        }
        if (!found)
          Fail(file_, LineOf(v, term.key_node), term.path,
               fmt::format("{} is not a value of {} (values: {})", ParamValueToString(value), axis->second->path,
                           grid_yaml::JoinNames(allowed)));
      }
    }
  }
}

void GridBuilder::ResolveBudget() {
  std::vector<std::string> names;
  for (const auto& [name, b] : budgets_.presets) names.push_back(name);
  auto unknown = [&](const std::string& name) {
    return fmt::format("unknown budget preset '{}'{}; presets in {}: {}", name, grid_yaml::DidYouMean(name, names),
                       budgets_.path, grid_yaml::JoinNames(names));
  };
  std::optional<std::string> own;  // the preset the grid names
  if (spec_.budget) {
    own = grid_yaml::ScalarText(spec_.budget->value, file_, "budget", spec_.budget->key_node);
    if (!budgets_.presets.count(*own) && !override_)
      Fail(file_, LineOf(spec_.budget->value, spec_.budget->key_node), "budget", unknown(*own));
  }
  if (override_) {
    if (!budgets_.presets.count(*override_)) throw UsageError("--budget: " + unknown(*override_));
    budget_name_ = *override_;
  } else if (own) {
    budget_name_ = *own;
  } else {
    Fail(file_, 1, "budget", "missing: name a preset (" + grid_yaml::JoinNames(names) + ") or pass --budget");
  }
  // The grid's budget keys refine its own preset: `--budget` naming that same preset (as `make reproduce-*` does
  // with BUDGET=quick) must run the grid as written; naming another preset replaces them.
  keep_grid_budget_keys_ = own == budget_name_;
  preset_ = budgets_.presets.at(budget_name_);
}

// Odometer over the factors; the first factor varies slowest.
std::vector<std::vector<size_t>> GridBuilder::Combinations() const {
  std::vector<std::vector<size_t>> out;
  std::vector<size_t> combo(spec_.factors.size(), 0);
  while (true) {
    out.push_back(combo);
    size_t i = combo.size();
    while (i > 0) {
      --i;
      if (++combo[i] < spec_.factors[i].size()) break;
      combo[i] = 0;
      if (i == 0) return out;
    }
    if (combo.empty()) return out;
  }
}

bool GridBuilder::Excluded(const std::map<std::string, ParamValue>& values) const {
  for (const grid_spec::Exclude& x : spec_.excludes) {
    bool all = true;
    for (const Entry& term : x.terms) {
      const ParamValue& actual = values.at(term.key);
      bool any = false;
      for (const YAML::Node& v : ListOrScalar(term.value)) any |= Canonical(term, v) == actual;
      all &= any;
    }
    if (all) return true;
  }
  return false;
}

GridBuilder::Combination GridBuilder::At(const std::vector<size_t>& combo) const {
  Combination c;
  for (size_t f = 0; f < combo.size(); ++f)
    for (const Entry& e : spec_.factors[f].axes) {
      c.axis_settings.emplace_back(&e, e.value[combo[f]]);
      c.values[e.key] = Canonical(e, e.value[combo[f]]);
    }
  auto take_special = [&](const Entry& e, const YAML::Node& v) {
    if (e.key == "method") c.method = v.Scalar();
    if (e.key == "task") c.task = v.Scalar();
    if (e.key == "seed") c.listed_seed = std::get<int64_t>(Canonical(e, v));
  };
  for (const Entry& e : spec_.fixed) take_special(e, e.value);
  for (const auto& [e, v] : c.axis_settings) take_special(*e, v);
  return c;
}

// Defaults, then fixed, then the method's overrides, then the axes; keys the method does not declare are skipped.
void GridBuilder::Resolve(const Combination& c, const methods::MethodInfo& info, ParamSet* params,
                          methods::Budget* budget) const {
  for (const ParamSpec& p : info.params) params->Set(p.name, p.default_value);
  *budget = preset_;
  auto apply = [&](const Entry& e, const YAML::Node& v) {
    if (const ParamSpec* p = FindParam(info, e.key)) {
      params->Set(e.key, grid_yaml::ConvertScalar(v, *p, file_, e.path, e.key_node));
    } else if (const ParamSpec* b = FindBudgetKey(e.key); b && keep_grid_budget_keys_) {
      SetBudgetValue(e.key, grid_yaml::ConvertScalar(v, *b, file_, e.path, e.key_node), budget);
    }
  };
  for (const Entry& e : spec_.fixed) apply(e, e.value);
  for (const grid_spec::MethodOverrides& m : spec_.per_method)
    if (m.method == c.method)
      for (const Entry& e : m.entries) apply(e, e.value);
  for (const auto& [e, v] : c.axis_settings) apply(*e, v);
}

std::vector<uint64_t> GridBuilder::SeedsFor(const Combination& c, const methods::Budget& budget) const {
  std::vector<uint64_t> seeds;
  if (c.listed_seed) {
    seeds = {*c.listed_seed};
  } else if (spec_.seed_rule.kind == grid_spec::SeedRule::Kind::kCount) {
    for (int64_t s = 0; s < spec_.seed_rule.count; ++s) seeds.push_back(spec_.seed_rule.start + s);
  } else {
    for (int64_t s = 0; s < budget.seeds; ++s) seeds.push_back(s);
  }
  return seeds;
}

// The method's own check of a resolved cell (MethodInfo::check_cell), reported at the line that set the key (the
// axis value, the fixed: or per-method entry; else the method's line).
void GridBuilder::CheckCell(const Combination& c, const methods::MethodInfo& info, const ParamSet& params) const {
  if (!info.check_cell) return;
  const std::optional<methods::ParamProblem> problem = info.check_cell(c.task, params);
  if (!problem) return;
  int key_line = 0, method_line = 1;  // later settings win, as in Resolve
  std::string where = problem->key;
  auto consider = [&](const Entry& e, const YAML::Node& v) {
    if (e.key == problem->key) {
      key_line = LineOf(v, e.key_node);
      where = e.path;
    } else if (e.key == "method") {
      method_line = LineOf(v, e.key_node);
    }
  };
  for (const Entry& e : spec_.fixed) consider(e, e.value);
  for (const grid_spec::MethodOverrides& m : spec_.per_method)
    if (m.method == c.method)
      for (const Entry& e : m.entries) consider(e, e.value);
  for (const auto& [e, v] : c.axis_settings) consider(*e, v);
  Fail(file_, key_line > 0 ? key_line : method_line, where,
       fmt::format("{} on task {}: {}", c.method, c.task, problem->message));
}

void GridBuilder::AddCells(const std::vector<size_t>& combo, Grid* grid, std::set<std::string>* ids) const {
  Combination c = At(combo);
  const methods::MethodInfo& info = *schema_.FindMethod(c.method);
  ParamSet params;
  methods::Budget budget;
  Resolve(c, info, &params, &budget);
  bool checked = false;  // the method's check applies to combinations that make a cell, not to excluded ones
  for (uint64_t seed : SeedsFor(c, budget)) {
    c.values["seed"] = static_cast<int64_t>(seed);
    if (Excluded(c.values)) continue;
    if (!checked) CheckCell(c, info, params);
    checked = true;
    Cell cell;
    cell.experiment = spec_.name;
    cell.method = c.method;
    cell.task = c.task;
    cell.seed = seed;
    cell.params = params;
    cell.budget = budget;
    cell.config = CellConfig(c.method, c.task, seed, params, budget, info.params);
    cell.id = CellId(cell.config);
    if (!ids->insert(cell.id).second) {
      ++grid->merged_duplicates;
      continue;
    }
    cell.index = static_cast<int>(grid->cells.size());
    grid->cells.push_back(std::move(cell));
  }
}

Grid GridBuilder::Build() {
  CollectMethodsAndTasks();
  CheckPerMethodNames();
  CheckAxes();
  CheckFixed();
  CheckExcludes();
  ResolveBudget();
  Grid grid;
  grid.path = file_;
  grid.name = spec_.name;
  grid.description = spec_.description;
  grid.budget_name = budget_name_;
  for (const Entry* e : grid_spec::AxisEntries(spec_)) grid.axes.push_back(e->key);
  if (spec_.seed_rule.kind != grid_spec::SeedRule::Kind::kList) grid.axes.push_back("seed");
  for (const methods::MethodInfo* m : methods_) {
    ParamSet& defaults = grid.method_defaults[m->name];
    for (const ParamSpec& p : m->params) defaults.Set(p.name, p.default_value);
  }
  std::set<std::string> ids;
  for (const std::vector<size_t>& combo : Combinations()) AddCells(combo, &grid, &ids);
  if (grid.cells.empty()) Fail(file_, 1, "exclude", "every combination is excluded; the grid has no cells");
  return grid;
}

}  // namespace

Grid LoadGridText(const std::string& yaml_text, const std::string& path, const BudgetPresets& budgets,
                  const GridSchema& schema, const std::optional<std::string>& budget_override) {
  grid_spec::GridSpec spec = grid_spec::ParseGridSpec(yaml_text, path);
  Grid grid = GridBuilder(spec, schema, budgets, budget_override).Build();
  grid.yaml_text = yaml_text;
  return grid;
}

Grid LoadGrid(const std::string& path, const std::optional<std::string>& budget_override,
              const std::optional<std::string>& budgets_path, const GridSchema& schema) {
  std::string text = grid_yaml::ReadFile(path);
  BudgetPresets budgets = LoadBudgets(budgets_path.value_or(DefaultBudgetsPath(path)));
  return LoadGridText(text, path, budgets, schema, budget_override);
}

Grid LoadGrid(const std::string& path, const std::optional<std::string>& budget_override,
              const std::optional<std::string>& budgets_path) {
  return LoadGrid(path, budget_override, budgets_path, RegistrySchema());
}

}  // namespace harness

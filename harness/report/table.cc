#include "harness/report/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace harness {
namespace {

using Setting = std::map<std::string, std::string>;

// Per method, the parameters that take more than one (normalized) value within one of its (method, task)s. A
// key whose value differs only between methods (two defaults of a shared key) or only between tasks (a per-task
// setting zipped with the task axis) is no axis: it belongs to the method's row or to the task's column.
std::map<std::string, std::set<std::string>> SweptKeysByMethod(const Grid& grid) {
  std::map<std::tuple<std::string, std::string, std::string>, std::set<std::string>> values;
  for (const Cell& c : grid.cells)
    for (const auto& [key, value] : c.params.values())
      values[{c.method, c.task, key}].insert(NormalizeValue(value));
  std::map<std::string, std::set<std::string>> keys;
  for (const auto& [method_task_key, seen] : values)
    if (seen.size() > 1) keys[std::get<0>(method_task_key)].insert(std::get<2>(method_task_key));
  return keys;
}

bool IsNumber(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

// The keys that make a method's rows: those it sweeps and those the paper's rows name, less the column key. A
// key that one method sweeps does not split another method's row.
struct RowKeys {
  std::map<std::string, std::vector<std::string>> by_method;
  std::vector<std::string> paper_only;  // for a method only the paper has
  const std::vector<std::string>& For(const std::string& method) const {
    auto it = by_method.find(method);
    return it == by_method.end() ? paper_only : it->second;
  }
};

// Which key makes the columns, and which keys (with the method) make the rows.
void ChooseAxes(const Grid& grid, const std::vector<PaperNumber>& paper, std::string* column_key, RowKeys* rows) {
  std::map<std::string, std::set<std::string>> swept_by_method = SweptKeysByMethod(grid);
  std::set<std::string> swept_set;
  for (const auto& [method, keys] : swept_by_method) swept_set.insert(keys.begin(), keys.end());
  std::vector<std::string> swept(swept_set.begin(), swept_set.end());
  std::set<std::string> paper_keys, tasks, paper_tasks;
  for (const PaperNumber& p : paper) {
    for (const auto& [k, v] : p.setting) paper_keys.insert(k);
    paper_tasks.insert(p.task);
  }
  for (const Cell& c : grid.cells) tasks.insert(c.task);
  *column_key = "task";
  bool one_task = tasks.size() == 1 && (paper_tasks.empty() || paper_tasks == tasks);
  if (one_task && !swept.empty()) {
    auto in_paper = std::find_if(swept.begin(), swept.end(), [&](const std::string& k) { return paper_keys.count(k); });
    *column_key = in_paper != swept.end() ? *in_paper : swept.front();
  }
  auto row_keys = [&](const std::set<std::string>& method_swept) {
    std::vector<std::string> keys;
    for (const std::string& k : method_swept)
      if (k != *column_key) keys.push_back(k);
    for (const std::string& k : paper_keys)
      if (k != *column_key && !method_swept.count(k)) keys.push_back(k);
    return keys;
  };
  rows->paper_only = row_keys({});
  for (const Cell& c : grid.cells)
    if (!rows->by_method.count(c.method)) rows->by_method[c.method] = row_keys(swept_by_method[c.method]);
}

Setting CellSetting(const Cell& cell, const std::vector<std::string>& keys) {
  Setting s;
  for (const std::string& k : keys)
    if (cell.params.Has(k)) s[k] = NormalizeValue(cell.params.values().at(k));
  return s;
}

// A key the paper's row does not name stands at the method's declared default: the paper ran the method as
// declared, our sweep adds the other values (tableC2's place pre-pose).
Setting PaperSetting(const PaperNumber& p, const std::vector<std::string>& keys, const Grid& grid) {
  Setting s;
  auto defaults = grid.method_defaults.find(p.method);
  for (const std::string& k : keys) {
    if (p.setting.count(k)) s[k] = NormalizeText(p.setting.at(k));
    else if (defaults != grid.method_defaults.end() && defaults->second.Has(k))
      s[k] = NormalizeValue(defaults->second.Get(k));
  }
  return s;
}

std::string RowName(const std::string& method, const Setting& setting) {
  std::string name = method;
  for (const auto& [k, v] : setting) name += fmt::format(" {}={}", k, v);
  return name;
}

// Finds or appends; returns the index.
size_t RowIndex(std::vector<TableRow>* rows, const std::string& method, const Setting& setting,
                const std::string& label) {
  for (size_t i = 0; i < rows->size(); ++i)
    if ((*rows)[i].method == method && (*rows)[i].setting == setting) return i;
  rows->push_back({label.empty() ? RowName(method, setting) : label, method, setting});
  return rows->size() - 1;
}

size_t ColumnIndex(std::vector<std::string>* columns, const std::string& value) {
  auto it = std::find(columns->begin(), columns->end(), value);
  if (it != columns->end()) return it - columns->begin();
  columns->push_back(value);
  return columns->size() - 1;
}

std::optional<std::string> CellColumn(const Cell& cell, const std::string& column_key) {
  if (column_key == "task") return cell.task;
  if (!cell.params.Has(column_key)) return std::nullopt;
  return NormalizeValue(cell.params.values().at(column_key));
}

// Numeric parameter columns read left to right in increasing value (sigma 0 ... 0.5).
void SortNumericColumns(ResultTable* t) {
  if (t->column_key == "task" || !std::all_of(t->columns.begin(), t->columns.end(), IsNumber)) return;
  std::sort(t->columns.begin(), t->columns.end(),
            [](const std::string& a, const std::string& b) { return std::stod(a) < std::stod(b); });
}

// Per-cell values of our finished cells, grouped by (row, column).
struct Collected {
  TableEntry entry;
  std::vector<double> final_values, max_values;
};

void AddCell(const Cell& cell, const StoredCell* stored, Collected* out) {
  out->entry.expected++;
  if (stored == nullptr) return;
  // Only a done cell's last point is its final one: a running, interrupted or failed cell counts as pending
  // or failed, however far its curve got.
  if (stored->status != "done" || stored->curve.empty()) {
    if (stored->status == "failed") out->entry.failed++;
    if (stored->status == "done") out->entry.done_empty++;
    return;
  }
  out->entry.finished++;
  out->entry.finished_ids.push_back(cell.id);
  out->entry.eval_episodes += stored->eval_episodes;
  for (const auto& [reason, count] : stored->failures) out->entry.failures[reason] += count;
  out->final_values.push_back(FinalSuccess(stored->curve));
  double best = 0;
  for (const StoredPoint& p : stored->curve) best = std::max(best, p.success_rate);
  out->max_values.push_back(best);
}

void NoteStaleCells(const Grid& grid, const std::vector<StoredCell>& stored, ResultTable* t) {
  std::set<std::string> ids;
  for (const Cell& c : grid.cells) ids.insert(c.id);
  std::map<std::string, int> by_budget;
  for (const StoredCell& s : stored)
    if (!ids.count(s.id)) by_budget[s.budget]++;
  for (const auto& [budget, count] : by_budget) {
    if (budget != grid.budget_name)
      t->notes.push_back(fmt::format("{} stored cells of '{}' ran at budget '{}' and are not shown (pass --budget {})",
                                     count, grid.name, budget, budget));
    else
      t->notes.push_back(fmt::format("{} stored cells of '{}' at budget '{}' have a config that the grid no longer "
                                     "expands to (code defaults or the grid changed) and are not shown",
                                     count, grid.name, budget));
  }
}

void PlacePaperNumbers(const std::vector<PaperNumber>& paper, const RowKeys& row_keys, const Grid& grid,
                       ResultTable* t, std::vector<std::vector<std::optional<PaperNumber>>>* placed) {
  for (const PaperNumber& p : paper) {
    std::string column = t->column_key == "task" ? p.task : "";
    if (t->column_key != "task") {
      if (!p.setting.count(t->column_key)) {
        t->notes.push_back(fmt::format("paper row '{}' on {} has no {} and is not shown", p.label, p.task,
                                       t->column_key));
        continue;
      }
      column = NormalizeText(p.setting.at(t->column_key));
    }
    size_t r = RowIndex(&t->rows, p.method, PaperSetting(p, row_keys.For(p.method), grid), p.label);
    size_t c = ColumnIndex(&t->columns, column);
    placed->resize(std::max(placed->size(), r + 1));
    (*placed)[r].resize(std::max((*placed)[r].size(), c + 1));
    (*placed)[r][c] = p;
  }
}

}  // namespace

double FinalSuccess(const std::vector<StoredPoint>& curve) {
  if (curve.empty()) return 0.0;
  const size_t n = std::min<size_t>(kFinalPoints, curve.size());
  double sum = 0;
  for (size_t i = curve.size() - n; i < curve.size(); ++i) sum += curve[i].success_rate;
  return sum / static_cast<double>(n);
}

SeedSummary Summarize(const std::vector<double>& values) {
  SeedSummary s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  for (double v : values) s.mean += v / s.n;
  if (s.n < 2) return s;
  double sq = 0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / (s.n - 1));
  return s;
}

std::string NormalizeText(const std::string& text) {
  if (!IsNumber(text)) return text;
  return fmt::format("{}", std::strtod(text.c_str(), nullptr));
}

std::string NormalizeValue(const ParamValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<int64_t>(&value)) return fmt::format("{}", static_cast<double>(*i));
  if (const auto* d = std::get_if<double>(&value)) return fmt::format("{}", *d);
  return NormalizeText(std::get<std::string>(value));
}

ResultTable BuildTable(const Grid& grid, const std::vector<StoredCell>& stored, const std::vector<PaperTable>& paper) {
  ResultTable t;
  t.grid_name = grid.name;
  t.description = grid.description;
  if (!grid.cells.empty()) t.budget = grid.cells.front().budget;
  for (const Cell& c : grid.cells)
    t.budget_differs |= c.budget.train_episodes != t.budget.train_episodes ||
                        c.budget.eval_every != t.budget.eval_every || c.budget.eval_episodes != t.budget.eval_episodes;
  std::vector<PaperNumber> numbers;
  for (const PaperTable& table : paper) {
    t.paper_titles.push_back(table.title);
    numbers.insert(numbers.end(), table.numbers.begin(), table.numbers.end());
  }
  RowKeys row_keys;
  ChooseAxes(grid, numbers, &t.column_key, &row_keys);

  // Paper rows and columns first (the paper's order), then what only the grid has.
  std::vector<std::vector<std::optional<PaperNumber>>> placed;
  PlacePaperNumbers(numbers, row_keys, grid, &t, &placed);
  std::map<std::string, const StoredCell*> by_id;
  for (const StoredCell& s : stored) by_id[s.id] = &s;
  std::map<std::pair<size_t, std::string>, Collected> collected;
  std::map<std::string, int> without_column_key;  // method -> cells not shown
  for (const Cell& cell : grid.cells) {
    std::optional<std::string> column = CellColumn(cell, t.column_key);
    if (!column) {
      without_column_key[cell.method]++;
      continue;
    }
    size_t r = RowIndex(&t.rows, cell.method, CellSetting(cell, row_keys.For(cell.method)), "");
    ColumnIndex(&t.columns, *column);
    auto it = by_id.find(cell.id);
    AddCell(cell, it == by_id.end() ? nullptr : it->second, &collected[{r, *column}]);
  }
  // Remember each paper number by column name before the numeric sort reorders the columns.
  std::vector<std::string> unsorted = t.columns;
  SortNumericColumns(&t);
  t.entries.assign(t.rows.size(), std::vector<TableEntry>(t.columns.size()));
  for (size_t r = 0; r < t.rows.size(); ++r) {
    for (size_t c = 0; c < t.columns.size(); ++c) {
      auto found = collected.find({r, t.columns[c]});
      if (found != collected.end()) {
        found->second.entry.final_success = Summarize(found->second.final_values);
        found->second.entry.max_success = Summarize(found->second.max_values);
        t.entries[r][c] = found->second.entry;
      }
      size_t pc = std::find(unsorted.begin(), unsorted.end(), t.columns[c]) - unsorted.begin();
      if (r < placed.size() && pc < placed[r].size()) t.entries[r][c].paper = placed[r][pc];
    }
  }
  std::vector<nlohmann::json> configs;
  for (const Cell& cell : grid.cells) {
    auto it = by_id.find(cell.id);
    configs.push_back(it != by_id.end() && it->second->config.is_object() ? it->second->config : cell.config);
  }
  t.settings = DescribeSettings(configs);
  for (const auto& [method, count] : without_column_key)
    t.notes.push_back(fmt::format("{} cells of '{}' are not shown: the method does not declare {}", count, method,
                                  t.column_key));
  NoteStaleCells(grid, stored, &t);
  return t;
}

}  // namespace harness

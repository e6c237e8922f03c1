#include "harness/store/results_csv.h"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "harness/api/errors.h"

namespace harness {
namespace {

CsvColumn Int(std::string name, bool nullable = true) { return {std::move(name), ColumnType::kInt, nullable}; }
CsvColumn Real(std::string name, bool nullable = true) { return {std::move(name), ColumnType::kReal, nullable}; }
CsvColumn Text(std::string name, bool nullable = true) { return {std::move(name), ColumnType::kText, nullable}; }
CsvColumn Member(CsvColumn column) {
  column.membership = true;
  return column;
}

std::vector<CsvColumn> Select(const ResultFile& file, bool membership) {
  std::vector<CsvColumn> out;
  for (const CsvColumn& c : file.columns)
    if (c.membership == membership) out.push_back(c);
  return out;
}

size_t RowIndex(const std::string& name) {
  static const std::vector<CsvColumn> cols = Select(CellsFile(), false);
  for (size_t i = 0; i < cols.size(); ++i)
    if (cols[i].name == name) return i;
  throw std::logic_error("results_csv: cells.csv has no column " + name);
}

// "?2, ?3, ?4" for n = 3, first = 2.
std::string Placeholders(size_t n, int first) {
  std::string out;
  for (size_t i = 0; i < n; ++i) out += fmt::format("{}?{}", i ? ", " : "", first + static_cast<int>(i));
  return out;
}

std::string Names(const std::vector<CsvColumn>& columns) {
  std::string out;
  for (const CsvColumn& c : columns) out += (out.empty() ? "" : ", ") + c.name;
  return out;
}

DbValue ReadValue(const Stmt& q, int col, ColumnType type) {
  if (q.IsNull(col)) return std::monostate{};
  switch (type) {
    case ColumnType::kInt: return q.Int(col);
    case ColumnType::kReal: return q.Double(col);
    case ColumnType::kText: return q.Text(col);
  }
  return std::monostate{};
}

void BindValue(Stmt& q, int i, const DbValue& v) {
  if (const auto* n = std::get_if<int64_t>(&v)) q.Bind(i, *n);
  else if (const auto* d = std::get_if<double>(&v)) q.Bind(i, *d);
  else if (const auto* s = std::get_if<std::string>(&v)) q.Bind(i, *s);
  else q.BindNull(i);
}

// Rows of `columns` FROM `from_where` (its ?1, ?2 bound to `binds`), in `order`.
std::vector<DbRow> ReadRows(Store& store, const std::vector<CsvColumn>& columns, const std::string& from_where,
                            const std::string& order, const std::vector<std::string>& binds) {
  Stmt q(store.db(), fmt::format("SELECT {} FROM {} ORDER BY {}", Names(columns), from_where, order));
  for (size_t i = 0; i < binds.size(); ++i) q.Bind(static_cast<int>(i) + 1, binds[i]);
  std::vector<DbRow> rows;
  while (q.Step()) {
    DbRow row;
    for (size_t i = 0; i < columns.size(); ++i) row.push_back(ReadValue(q, static_cast<int>(i), columns[i].type));
    rows.push_back(std::move(row));
  }
  return rows;
}

int64_t EvalEvery(const CellResults& c) {
  const DbValue& config = c.row[RowIndex("config")];
  const auto* text = std::get_if<std::string>(&config);
  nlohmann::json j = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
  if (!j.is_object() || !j.contains("budget") || !j["budget"].contains("eval_every") ||
      !j["budget"]["eval_every"].is_number_integer() || j["budget"]["eval_every"].get<int64_t>() < 1)
    throw std::runtime_error(fmt::format("cell {}: its config has no budget.eval_every >= 1", c.id()));
  return j["budget"]["eval_every"].get<int64_t>();
}

// Training episodes summed per evaluation interval [k * eval_every, (k + 1) * eval_every) of ep_index.
std::vector<DbRow> SumTrainEpisodes(Store& store, const CellResults& c) {
  Stmt q(store.db(), "SELECT ep_index, success, ep_return, length, stages_completed FROM episodes "
                     "WHERE cell_id = ?1 AND phase = 'train' ORDER BY ep_index");
  q.Bind(1, c.id());
  std::map<int64_t, std::array<int64_t, 4>> counts;  // from -> episodes, successes, length_sum, stages_sum
  std::map<int64_t, double> returns;
  int64_t every = 0;
  while (q.Step()) {
    if (every == 0) every = EvalEvery(c);
    const int64_t from = q.Int(0) / every * every;
    std::array<int64_t, 4>& n = counts[from];
    n[0] += 1;
    n[1] += q.Int(1) != 0;
    n[2] += q.Int(3);
    n[3] += q.Int(4);
    returns[from] += q.Double(2);
  }
  std::vector<DbRow> rows;
  for (const auto& [from, n] : counts)
    rows.push_back({from, from + every, n[0], n[1], returns[from], n[2], n[3]});
  return rows;
}

// Intervals an import stored as train_interval.<column> metrics at step episodes_from.
std::vector<DbRow> IntervalsFromMetrics(const std::map<int64_t, std::map<std::string, double>>& by_step,
                                        const std::string& id) {
  std::vector<DbRow> rows;
  for (const auto& [from, values] : by_step) {
    DbRow row = {from};
    for (size_t i = 1; i < TrainIntervalsFile().columns.size(); ++i) {
      const CsvColumn& col = TrainIntervalsFile().columns[i];
      auto it = values.find(col.name);
      if (it == values.end())
        throw std::runtime_error(fmt::format("cell {}: metric {}{} at step {} is missing", id, kTrainIntervalPrefix,
                                             col.name, from));
      if (col.type == ColumnType::kInt) row.push_back(static_cast<int64_t>(std::llround(it->second)));
      else row.push_back(it->second);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

void ReadMetrics(Store& store, CellResults* c) {
  Stmt q(store.db(), "SELECT key, step, value FROM metrics WHERE cell_id = ?1 ORDER BY key, step");
  q.Bind(1, c->id());
  const std::string prefix = kTrainIntervalPrefix;
  std::map<int64_t, std::map<std::string, double>> intervals;
  while (q.Step()) {
    const std::string key = q.Text(0);
    if (key.rfind(prefix, 0) == 0) intervals[q.Int(1)][key.substr(prefix.size())] = q.Double(2);
    else c->metrics[{key, q.Int(1)}] = ReadValue(q, 2, ColumnType::kReal);
  }
  std::vector<DbRow> stored = IntervalsFromMetrics(intervals, c->id());
  if (!stored.empty() && !c->train_intervals.empty())
    throw std::runtime_error(fmt::format("cell {} has both training episodes and {}* metrics; export cannot tell which "
                                         "to write",
                                         c->id(), prefix));
  if (!stored.empty()) c->train_intervals = std::move(stored);
}

void CheckPhases(Store& store, const std::string& id) {
  Stmt q(store.db(), "SELECT DISTINCT phase FROM episodes WHERE cell_id = ?1 AND phase NOT IN ('train', 'eval')");
  q.Bind(1, id);
  if (q.Step())
    throw std::runtime_error(fmt::format("cell {} has episodes of phase '{}'; the results CSV holds train and eval",
                                         id, q.Text(0)));
}

std::string RowDifference(const char* what, const std::vector<CsvColumn>& columns, const std::vector<DbRow>& a,
                          const std::vector<DbRow>& b) {
  for (size_t r = 0; r < std::min(a.size(), b.size()); ++r)
    for (size_t i = 0; i < columns.size(); ++i)
      if (a[r][i] != b[r][i])
        return fmt::format("{} row {} ({} {}): {} {} vs {}", what, r + 1, columns[0].name, ValueText(a[r][0]),
                           columns[i].name, ValueText(a[r][i]), ValueText(b[r][i]));
  if (a.size() != b.size()) return fmt::format("{}: {} rows vs {}", what, a.size(), b.size());
  return "";
}

}  // namespace

const ResultFile& ManifestFile() {
  static const ResultFile f{"manifest.csv", {Text("key", false), Text("value")}, false};
  return f;
}

const ResultFile& ExperimentFile() {
  static const ResultFile f{"experiment.csv",
                            {Text("name", false), Text("description"), Text("grid_path"), Text("budget"),
                             Text("grid_yaml"), Real("created_at")},
                            false};
  return f;
}

const ResultFile& CellsFile() {
  static const ResultFile f{
      "cells.csv",
      {Text("id", false), Text("method", false), Text("task", false), Int("seed", false), Text("status", false),
       Int("attempts", false), Text("code_version"), Real("started_at"), Real("ended_at"), Text("host"), Int("pid"),
       Real("heartbeat"), Text("experiment"), Member(Int("cell_index", false)), Member(Real("registered_at")),
       Text("error"), Text("config", false)}};
  return f;
}

const ResultFile& CurveFile() {
  static const ResultFile f{"curve.csv",
                            {Int("episodes", false), Int("env_steps"), Real("wall_s"), Real("success_rate"),
                             Real("return_mean"), Real("stages_mean"), Int("n_eval")}};
  return f;
}

const ResultFile& EvalEpisodesFile() {
  static const ResultFile f{"eval_episodes.csv",
                            {Int("ep_index", false), Int("at_episode"), Int("success"), Real("ep_return"),
                             Int("length"), Int("stages_completed")}};
  return f;
}

const ResultFile& TrainIntervalsFile() {
  static const ResultFile f{"train_intervals.csv",
                            {Int("episodes_from", false), Int("episodes_to", false), Int("episodes", false),
                             Int("successes", false), Real("return_sum", false), Int("length_sum", false),
                             Int("stages_sum", false)}};
  return f;
}

CsvField FormatValue(const DbValue& v) {
  if (const auto* n = std::get_if<int64_t>(&v)) return std::to_string(*n);
  if (const auto* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return std::nullopt;
}

std::string ValueText(const DbValue& v) {
  CsvField f = FormatValue(v);
  return f ? *f : "NULL";
}

DbValue ParseValue(const CsvField& field, const CsvColumn& column, const std::string& where) {
  if (!field || (column.type == ColumnType::kReal && *field == "nan")) {
    if (!column.nullable)
      throw UsageError(fmt::format("{}: column {}: empty, but a value is required", where, column.name));
    return std::monostate{};
  }
  const std::string& s = *field;
  char* end = nullptr;
  errno = 0;
  const bool padded = !s.empty() && (std::isspace(static_cast<unsigned char>(s.front())) ||
                                     std::isspace(static_cast<unsigned char>(s.back())));
  if (column.type != ColumnType::kText && padded)
    throw UsageError(fmt::format("{}: column {}: '{}' has spaces around the number", where, column.name, s));
  if (column.type == ColumnType::kInt) {
    const long long n = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
      throw UsageError(fmt::format("{}: column {}: '{}' is not an integer", where, column.name, s));
    return static_cast<int64_t>(n);
  }
  if (column.type == ColumnType::kReal) {
    const double d = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || std::isnan(d))
      throw UsageError(fmt::format("{}: column {}: '{}' is not a number", where, column.name, s));
    return d;
  }
  return s;
}

const DbValue& CellResults::Field(const std::string& name) const { return row.at(RowIndex(name)); }
const std::string& CellResults::id() const { return std::get<std::string>(Field("id")); }
const std::string& CellResults::status() const { return std::get<std::string>(Field("status")); }

bool CellResults::SameCell(const CellResults& o) const {
  return row == o.row && curve == o.curve && eval_episodes == o.eval_episodes &&
         train_intervals == o.train_intervals && metrics == o.metrics;
}

std::string FirstDifference(const CellResults& a, const CellResults& b) {
  const std::vector<CsvColumn> cols = Select(CellsFile(), false);
  for (size_t i = 0; i < cols.size(); ++i)
    if (a.row[i] != b.row[i]) {
      if (cols[i].name == "error" || cols[i].name == "config") return cols[i].name + " differs";
      return fmt::format("{} {} vs {}", cols[i].name, ValueText(a.row[i]), ValueText(b.row[i]));
    }
  for (const std::string& d : {RowDifference("curve", CurveFile().columns, a.curve, b.curve),
                               RowDifference("eval_episodes", EvalEpisodesFile().columns, a.eval_episodes,
                                             b.eval_episodes),
                               RowDifference("train_intervals", TrainIntervalsFile().columns, a.train_intervals,
                                             b.train_intervals)})
    if (!d.empty()) return d;
  for (const auto& [key, value] : a.metrics) {
    auto it = b.metrics.find(key);
    if (it == b.metrics.end()) return fmt::format("metric {} at step {}: {} vs none", key.first, key.second,
                                                  ValueText(value));
    if (it->second != value)
      return fmt::format("metric {} at step {}: {} vs {}", key.first, key.second, ValueText(value),
                         ValueText(it->second));
  }
  for (const auto& [key, value] : b.metrics)
    if (!a.metrics.count(key))
      return fmt::format("metric {} at step {}: none vs {}", key.first, key.second, ValueText(value));
  return "";
}

std::optional<DbRow> ReadExperimentRow(Store& store, const std::string& name) {
  std::vector<DbRow> rows = ReadRows(store, ExperimentFile().columns, "experiments WHERE name = ?1", "name", {name});
  if (rows.empty()) return std::nullopt;
  return rows[0];
}

void AddExperimentRow(Store& store, const DbRow& row) {
  const std::vector<CsvColumn>& cols = ExperimentFile().columns;
  Stmt q(store.db(), fmt::format("INSERT OR IGNORE INTO experiments({}) VALUES ({})", Names(cols),
                                 Placeholders(cols.size(), 1)));
  for (size_t i = 0; i < cols.size(); ++i) BindValue(q, static_cast<int>(i) + 1, row.at(i));
  q.Run();
}

std::optional<CellResults> ReadCellResults(Store& store, const std::string& experiment, const std::string& id) {
  CellResults c;
  std::vector<DbRow> row = ReadRows(store, Select(CellsFile(), false), "cells WHERE id = ?1", "id", {id});
  std::vector<DbRow> member = ReadRows(store, Select(CellsFile(), true),
                                       "experiment_cells WHERE cell_id = ?1 AND experiment = ?2", "cell_id",
                                       {id, experiment});
  if (row.empty()) return std::nullopt;
  c.row = std::move(row[0]);
  if (!member.empty()) c.membership = std::move(member[0]);
  CheckPhases(store, id);
  c.curve = ReadRows(store, CurveFile().columns, "curve WHERE cell_id = ?1", "episodes", {id});
  c.eval_episodes = ReadRows(store, EvalEpisodesFile().columns, "episodes WHERE cell_id = ?1 AND phase = 'eval'",
                             "ep_index", {id});
  c.train_intervals = SumTrainEpisodes(store, c);
  ReadMetrics(store, &c);
  return c;
}

void AddMembership(Store& store, const std::string& experiment, const CellResults& c) {
  if (c.membership.size() != 2) throw std::logic_error("AddMembership: the cell has no membership row");
  Stmt member(store.db(), "INSERT OR IGNORE INTO experiment_cells(experiment, cell_id, cell_index, registered_at) "
                          "VALUES (?1, ?2, ?3, ?4)");
  member.Bind(1, experiment).Bind(2, c.id());
  BindValue(member, 3, c.membership[0]);
  BindValue(member, 4, c.membership[1]);
  member.Run();
}

void WriteCellResults(Store& store, const std::string& experiment, const CellResults& c) {
  const std::string& id = c.id();
  for (const char* table : {"curve", "episodes", "metrics"}) {
    Stmt del(store.db(), fmt::format("DELETE FROM {} WHERE cell_id = ?1", table));
    del.Bind(1, id).Run();
  }
  const std::vector<CsvColumn> cols = Select(CellsFile(), false);
  Stmt cell(store.db(), fmt::format("INSERT OR REPLACE INTO cells({}) VALUES ({})", Names(cols),
                                    Placeholders(cols.size(), 1)));
  for (size_t i = 0; i < cols.size(); ++i) BindValue(cell, static_cast<int>(i) + 1, c.row[i]);
  cell.Run();
  AddMembership(store, experiment, c);
  Stmt curve(store.db(), fmt::format("INSERT INTO curve(cell_id, {}) VALUES (?1, {})", Names(CurveFile().columns),
                                     Placeholders(CurveFile().columns.size(), 2)));
  for (const DbRow& r : c.curve) {
    curve.Bind(1, id);
    for (size_t i = 0; i < r.size(); ++i) BindValue(curve, static_cast<int>(i) + 2, r[i]);
    curve.Run();
    curve.Reset();
  }
  Stmt eval(store.db(), fmt::format("INSERT INTO episodes(cell_id, phase, {}) VALUES (?1, 'eval', {})",
                                    Names(EvalEpisodesFile().columns), Placeholders(EvalEpisodesFile().columns.size(), 2)));
  for (const DbRow& r : c.eval_episodes) {
    eval.Bind(1, id);
    for (size_t i = 0; i < r.size(); ++i) BindValue(eval, static_cast<int>(i) + 2, r[i]);
    eval.Run();
    eval.Reset();
  }
  Stmt metric(store.db(), "INSERT INTO metrics(cell_id, key, step, value) VALUES (?1, ?2, ?3, ?4)");
  auto put = [&](const std::string& key, int64_t step, const DbValue& value) {
    metric.Bind(1, id).Bind(2, key).Bind(3, step);
    BindValue(metric, 4, value);
    metric.Run();
    metric.Reset();
  };
  for (const auto& [key, value] : c.metrics) put(key.first, key.second, value);
  for (const DbRow& r : c.train_intervals)
    for (size_t i = 1; i < r.size(); ++i) {
      const DbValue& v = r[i];
      const auto* n = std::get_if<int64_t>(&v);
      put(kTrainIntervalPrefix + TrainIntervalsFile().columns[i].name, std::get<int64_t>(r[0]),
          n ? DbValue(static_cast<double>(*n)) : v);
    }
}

}  // namespace harness

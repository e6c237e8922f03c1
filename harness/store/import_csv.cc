#include "harness/store/import_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "harness/api/errors.h"
#include "harness/grid/yaml.h"

namespace harness {
namespace {

namespace fs = std::filesystem;

// The records of one file after its header.
struct Table {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<CsvField>> records;
  std::vector<int> lines;  // line each record begins on
};

Table ReadTable(const std::string& path) {
  if (!fs::is_regular_file(path))
    throw UsageError(fmt::format("{}: no such file (is the folder one that `psl-harness export GRID` wrote?)", path));
  CsvReader reader(grid_yaml::ReadFile(path), path);
  Table t;
  t.path = path;
  std::vector<CsvField> fields;
  if (!reader.Next(&fields)) throw UsageError(fmt::format("{}:1: the file is empty; expected a header line", path));
  for (const CsvField& f : fields) t.header.push_back(f.value_or(""));
  while (reader.Next(&fields)) {
    t.records.push_back(fields);
    t.lines.push_back(reader.line());
  }
  return t;
}

std::string Where(const Table& t, size_t record) { return fmt::format("{}:{}", t.path, t.lines[record]); }

// After the header is checked: every record has as many fields as the header.
void CheckFieldCounts(const Table& t) {
  for (size_t r = 0; r < t.records.size(); ++r)
    if (t.records[r].size() != t.header.size())
      throw UsageError(fmt::format("{}: {} fields, but the header has {} (a truncated or edited line?)", Where(t, r),
                                   t.records[r].size(), t.header.size()));
}

// Where each of `expected` sits in the header; a missing, unknown or repeated column is an error.
std::vector<size_t> MapColumns(const Table& t, const std::vector<std::string>& expected) {
  std::map<std::string, size_t> at;
  for (size_t i = 0; i < t.header.size(); ++i)
    if (!at.emplace(t.header[i], i).second)
      throw UsageError(fmt::format("{}:1: column '{}' appears twice", t.path, t.header[i]));
  std::vector<size_t> positions;
  for (const std::string& name : expected) {
    auto it = at.find(name);
    if (it == at.end())
      throw UsageError(fmt::format("{}:1: missing column '{}' (format version {} has: {})", t.path, name,
                                   kResultsFormatVersion, fmt::join(expected, ", ")));
    positions.push_back(it->second);
    at.erase(it);
  }
  if (!at.empty())
    throw UsageError(fmt::format("{}:1: unknown column '{}' (format version {} has: {})", t.path, at.begin()->first,
                                 kResultsFormatVersion, fmt::join(expected, ", ")));
  CheckFieldCounts(t);
  return positions;
}

std::vector<std::string> ColumnNames(const ResultFile& file) {
  std::vector<std::string> names;
  if (file.per_cell) names.push_back("cell");
  for (const CsvColumn& c : file.columns) names.push_back(c.name);
  return names;
}

struct Manifest {
  Table table;
  std::map<std::string, size_t> record;  // key -> record index
  const std::string& Value(const std::string& key) const {
    auto it = record.find(key);
    if (it == record.end()) throw UsageError(fmt::format("{}: no '{}' row", table.path, key));
    return *table.records[it->second][1];
  }
  int64_t Count(const std::string& key) const {
    Value(key);
    const size_t r = record.at(key);
    return std::get<int64_t>(ParseValue(table.records[r][1], {key, ColumnType::kInt, false}, Where(table, r)));
  }
  std::string WhereOf(const std::string& key) const { return Where(table, record.at(key)); }
};

Manifest ReadManifest(const std::string& dir) {
  Manifest m;
  m.table = ReadTable((fs::path(dir) / ManifestFile().name).string());
  if (m.table.header != ColumnNames(ManifestFile()))
    throw UsageError(fmt::format("{}:1: the header must be 'key,value'", m.table.path));
  CheckFieldCounts(m.table);
  for (size_t r = 0; r < m.table.records.size(); ++r) {
    const std::vector<CsvField>& f = m.table.records[r];
    if (!f[0] || !f[1]) throw UsageError(fmt::format("{}: an empty key or value", Where(m.table, r)));
    if (!m.record.emplace(*f[0], r).second)
      throw UsageError(fmt::format("{}: key '{}' appears twice", Where(m.table, r), *f[0]));
  }
  const std::string& version = m.Value("format_version");
  if (version != std::to_string(kResultsFormatVersion))
    throw UsageError(fmt::format("{}: format_version {} is not one this psl-harness reads (it reads {}; a newer "
                                 "psl-harness wrote this folder?)",
                                 m.WhereOf("format_version"), version, kResultsFormatVersion));
  return m;
}

Table ReadCounted(const std::string& dir, const std::string& name, const Manifest& m) {
  Table t = ReadTable((fs::path(dir) / name).string());
  const int64_t expected = m.Count("rows." + name);
  if (static_cast<int64_t>(t.records.size()) != expected)
    throw UsageError(fmt::format("{}: {} rows, but {} counts {} (a truncated or edited file?)", t.path,
                                 t.records.size(), m.WhereOf("rows." + name), expected));
  return t;
}

DbRow ParseRow(const Table& t, size_t r, const std::vector<CsvColumn>& columns, const std::vector<size_t>& at,
               size_t first) {
  DbRow row;
  for (size_t i = 0; i < columns.size(); ++i)
    row.push_back(ParseValue(t.records[r][at[first + i]], columns[i], Where(t, r)));
  return row;
}

// config[key] as a value of the store: a text, an integer, else NULL.
DbValue JsonValue(const nlohmann::json& config, const char* key) {
  if (!config.contains(key)) return std::monostate{};
  const nlohmann::json& v = config.at(key);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return v.get<int64_t>();
  return std::monostate{};
}

// The config must be the one the id names, with this method, task and seed. Whether it still validates against
// this build's methods and tasks is only reported: a parameter added since makes every cell of that method
// stale here, as it would in the store the folder came from (`table` notes stale cells instead of showing them).
// Returns "" or why the config does not validate.
std::string CheckConfig(const CellResults& c, const std::string& grid, const GridSchema& schema,
                        const std::string& where) {
  const nlohmann::json config = nlohmann::json::parse(std::get<std::string>(c.Field("config")), nullptr, false);
  if (config.is_discarded() || !config.is_object())
    throw UsageError(fmt::format("{}: column config: not a JSON object", where));
  if (CellId(config) != c.id())
    throw UsageError(fmt::format("{}: column id: {} is not the sha256 of the row's config ({}; was the config "
                                 "edited?)",
                                 where, c.id(), CellId(config)));
  for (const char* name : {"method", "task", "seed"})
    if (c.Field(name) != JsonValue(config, name))
      throw UsageError(fmt::format("{}: column {}: {}, but the row's config says {}", where, name,
                                   ValueText(c.Field(name)), ValueText(JsonValue(config, name))));
  static const std::set<std::string> kStatuses = {"pending", "running", "done", "failed", "interrupted"};
  if (!kStatuses.count(c.status()))
    throw UsageError(fmt::format("{}: column status: '{}' is none of pending, running, done, failed, interrupted",
                                 where, c.status()));
  try {
    CellFromConfig(config, grid, schema);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<CellResults> ReadCells(const Table& t, const std::string& grid, const GridSchema& schema,
                                   std::vector<std::string>* stale) {
  const std::vector<size_t> at = MapColumns(t, ColumnNames(CellsFile()));
  std::vector<CellResults> cells;
  std::map<std::string, int> seen;  // id -> line
  for (size_t r = 0; r < t.records.size(); ++r) {
    const int64_t number = std::get<int64_t>(ParseValue(t.records[r][at[0]], {"cell", ColumnType::kInt, false},
                                                        Where(t, r)));
    if (number != static_cast<int64_t>(r))
      throw UsageError(fmt::format("{}: column cell: {}, but rows are numbered 0, 1, ... in order (expected {})",
                                   Where(t, r), number, r));
    CellResults c;
    for (size_t i = 0; i < CellsFile().columns.size(); ++i) {
      const CsvColumn& col = CellsFile().columns[i];
      (col.membership ? c.membership : c.row).push_back(ParseValue(t.records[r][at[i + 1]], col, Where(t, r)));
    }
    if (std::string why = CheckConfig(c, grid, schema, Where(t, r)); !why.empty())
      stale->push_back(fmt::format("{}: cell {} (code version {}): {}", Where(t, r), c.id().substr(0, 10),
                                   ValueText(c.Field("code_version")), why));
    if (auto [it, fresh] = seen.emplace(c.id(), t.lines[r]); !fresh)
      throw UsageError(fmt::format("{}: cell {} repeats line {}", Where(t, r), c.id(), it->second));
    cells.push_back(std::move(c));
  }
  return cells;
}

// The `cell` field of record r: a row number of cells.csv.
size_t CellNumber(const Table& t, size_t r, size_t at, size_t cells) {
  const int64_t n = std::get<int64_t>(ParseValue(t.records[r][at], {"cell", ColumnType::kInt, false}, Where(t, r)));
  if (n < 0 || n >= static_cast<int64_t>(cells))
    throw UsageError(
        fmt::format("{}: column cell: {} is no row of cells.csv (it has {} rows)", Where(t, r), n, cells));
  return static_cast<size_t>(n);
}

// Rows of a per-cell file into `member` of each cell, ascending in the first column, which must not repeat.
void ReadPerCell(const Table& t, const ResultFile& file, std::vector<CellResults>* cells,
                 std::vector<DbRow> CellResults::*member) {
  const std::vector<size_t> at = MapColumns(t, ColumnNames(file));
  std::map<std::pair<size_t, int64_t>, int> seen;
  for (size_t r = 0; r < t.records.size(); ++r) {
    const size_t cell = CellNumber(t, r, at[0], cells->size());
    DbRow row = ParseRow(t, r, file.columns, at, 1);
    const int64_t key = std::get<int64_t>(row[0]);
    if (auto [it, fresh] = seen.emplace(std::make_pair(cell, key), t.lines[r]); !fresh)
      throw UsageError(fmt::format("{}: cell {} {} {} repeats line {}", Where(t, r), cell, file.columns[0].name, key,
                                   it->second));
    ((*cells)[cell].*member).push_back(std::move(row));
  }
  for (CellResults& c : *cells)
    std::stable_sort((c.*member).begin(), (c.*member).end(),
                     [](const DbRow& a, const DbRow& b) { return std::get<int64_t>(a[0]) < std::get<int64_t>(b[0]); });
}

void ReadMetrics(const Table& t, std::vector<CellResults>* cells) {
  if (t.header.size() < 2 || t.header[0] != "cell" || t.header[1] != "step")
    throw UsageError(fmt::format("{}:1: the header must begin with 'cell,step', then one column per metric key", t.path));
  std::set<std::string> keys;
  for (size_t i = 2; i < t.header.size(); ++i) {
    const std::string& key = t.header[i];
    if (key.empty() || key.rfind(kTrainIntervalPrefix, 0) == 0 || !keys.insert(key).second)
      throw UsageError(fmt::format("{}:1: column {}: '{}' is no metric key (empty, repeated, or the reserved {}*)",
                                   t.path, i + 1, key, kTrainIntervalPrefix));
  }
  CheckFieldCounts(t);
  std::map<std::pair<size_t, int64_t>, int> seen;
  for (size_t r = 0; r < t.records.size(); ++r) {
    const size_t cell = CellNumber(t, r, 0, cells->size());
    const int64_t step =
        std::get<int64_t>(ParseValue(t.records[r][1], {"step", ColumnType::kInt, false}, Where(t, r)));
    if (auto [it, fresh] = seen.emplace(std::make_pair(cell, step), t.lines[r]); !fresh)
      throw UsageError(fmt::format("{}: cell {} step {} repeats line {}", Where(t, r), cell, step, it->second));
    for (size_t i = 2; i < t.header.size(); ++i) {
      const CsvField& f = t.records[r][i];
      if (!f) continue;  // no metric of this key at this step
      (*cells)[cell].metrics[{t.header[i], step}] = ParseValue(f, {t.header[i], ColumnType::kReal, true}, Where(t, r));
    }
  }
}

DbRow ReadExperiment(const Table& t, const std::string& grid) {
  const std::vector<size_t> at = MapColumns(t, ColumnNames(ExperimentFile()));
  if (t.records.size() != 1) throw UsageError(fmt::format("{}: {} rows, expected 1", t.path, t.records.size()));
  DbRow row = ParseRow(t, 0, ExperimentFile().columns, at, 0);
  if (std::get<std::string>(row[0]) != grid)
    throw UsageError(fmt::format("{}: name '{}', but manifest.csv says grid '{}'", Where(t, 0),
                                 std::get<std::string>(row[0]), grid));
  return row;
}

std::string Describe(const CellResults& c) {
  return fmt::format("{} {} seed={} ({})", ValueText(c.Field("method")), ValueText(c.Field("task")),
                     ValueText(c.Field("seed")), c.id().substr(0, 10));
}

}  // namespace

ResultsFolder ReadResultsFolder(const std::string& dir) { return ReadResultsFolder(dir, RegistrySchema()); }

ResultsFolder ReadResultsFolder(const std::string& dir, const GridSchema& schema) {
  if (!fs::is_directory(dir)) throw UsageError(fmt::format("{}: no such folder", dir));
  const Manifest m = ReadManifest(dir);
  ResultsFolder folder;
  folder.dir = dir;
  folder.grid = m.Value("grid");
  folder.budget = m.Value("budget");
  folder.experiment = ReadExperiment(ReadCounted(dir, ExperimentFile().name, m), folder.grid);
  folder.cells = ReadCells(ReadCounted(dir, CellsFile().name, m), folder.grid, schema, &folder.stale);
  if (static_cast<int64_t>(folder.cells.size()) != m.Count("cells"))
    throw UsageError(fmt::format("{}: {} cells, but {} counts {}", CellsFile().name, folder.cells.size(),
                                 m.WhereOf("cells"), m.Count("cells")));
  ReadPerCell(ReadCounted(dir, CurveFile().name, m), CurveFile(), &folder.cells, &CellResults::curve);
  ReadPerCell(ReadCounted(dir, EvalEpisodesFile().name, m), EvalEpisodesFile(), &folder.cells,
              &CellResults::eval_episodes);
  ReadPerCell(ReadCounted(dir, TrainIntervalsFile().name, m), TrainIntervalsFile(), &folder.cells,
              &CellResults::train_intervals);
  ReadMetrics(ReadCounted(dir, kMetricsFileName, m), &folder.cells);
  return folder;
}

ImportSummary ImportResults(Store& store, const ResultsFolder& folder) {
  ImportSummary summary;
  std::vector<std::string> conflicts;
  WriteTxn txn(store);
  summary.experiment_added = !ReadExperimentRow(store, folder.grid).has_value();
  AddExperimentRow(store, folder.experiment);
  for (const CellResults& c : folder.cells) {
    std::optional<CellResults> have = ReadCellResults(store, folder.grid, c.id());
    if (!have) {
      WriteCellResults(store, folder.grid, c);
      summary.added += 1;
    } else if (have->SameCell(c)) {
      AddMembership(store, folder.grid, c);
      summary.unchanged += 1;
    } else if (have->status() != "done" && have->status() != "running" &&
               (c.status() == "done" ||
                (have->status() == "pending" && have->curve.empty() && have->eval_episodes.empty() &&
                 have->train_intervals.empty() && have->metrics.empty()))) {
      WriteCellResults(store, folder.grid, c);
      summary.replaced += 1;
    } else {
      conflicts.push_back(fmt::format("  {}: the store has it {}, the folder {}; first difference (store vs folder): {}",
                                      Describe(c), have->status(), c.status(), FirstDifference(*have, c)));
    }
  }
  if (!conflicts.empty())
    throw UsageError(fmt::format("import: {} of the {} cells in {} conflict with {} (nothing was imported):\n{}\n"
                                 "Import into another database (--db), or remove those cells from this one first.",
                                 conflicts.size(), folder.cells.size(), folder.dir, store.path(),
                                 fmt::join(conflicts, "\n")));
  txn.Commit();
  return summary;
}

}  // namespace harness

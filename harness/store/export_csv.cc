#include "harness/store/export_csv.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <vector>

#include "harness/api/errors.h"
#include "harness/store/results_csv.h"

namespace harness {
namespace {

namespace fs = std::filesystem;

struct FileText {
  std::string name;
  std::string text;
  int64_t rows = 0;
};

std::string Header(const ResultFile& file) {
  std::vector<CsvField> names;
  if (file.per_cell) names.push_back("cell");
  for (const CsvColumn& c : file.columns) names.push_back(c.name);
  return CsvLine(names);
}

// One line per row, each prefixed with the cell's number.
void AddRows(size_t cell, const std::vector<DbRow>& rows, FileText* out) {
  for (const DbRow& row : rows) {
    std::vector<CsvField> fields = {std::to_string(cell)};
    for (const DbValue& v : row) fields.push_back(FormatValue(v));
    out->text += CsvLine(fields);
    out->rows += 1;
  }
}

// The cells.csv line of one cell: its number, then the file's columns in order (row and membership interleaved).
std::string CellLine(size_t cell, const CellResults& c) {
  std::vector<CsvField> fields = {std::to_string(cell)};
  size_t r = 0, m = 0;
  for (const CsvColumn& col : CellsFile().columns)
    fields.push_back(FormatValue(col.membership ? c.membership.at(m++) : c.row.at(r++)));
  return CsvLine(fields);
}

// metrics.csv: one column per key over all cells (sorted), one row per (cell, step).
FileText MetricsFile(const std::vector<CellResults>& cells) {
  std::set<std::string> keys;
  for (const CellResults& c : cells)
    for (const auto& [key_step, value] : c.metrics) keys.insert(key_step.first);
  std::vector<CsvField> header = {"cell", "step"};
  header.insert(header.end(), keys.begin(), keys.end());
  FileText out{kMetricsFileName, CsvLine(header)};
  const std::vector<std::string> order(keys.begin(), keys.end());
  for (size_t i = 0; i < cells.size(); ++i) {
    std::map<int64_t, std::map<std::string, DbValue>> by_step;
    for (const auto& [key_step, value] : cells[i].metrics) by_step[key_step.second][key_step.first] = value;
    for (const auto& [step, values] : by_step) {
      std::vector<CsvField> fields = {std::to_string(i), std::to_string(step)};
      for (const std::string& key : order) {
        auto it = values.find(key);
        if (it == values.end()) fields.push_back(std::nullopt);
        else fields.push_back(FormatValue(it->second).value_or("nan"));
      }
      out.text += CsvLine(fields);
      out.rows += 1;
    }
  }
  return out;
}

// The store's row for the grid; a grid never run under its own name (all its cells ran in other grids) gets the
// row `run` would have written, from the grid file, with no creation time.
FileText ExperimentText(Store& store, const Grid& grid) {
  std::optional<DbRow> row = ReadExperimentRow(store, grid.name);
  if (!row) row = DbRow{grid.name, grid.description, grid.path, grid.budget_name, grid.yaml_text, std::monostate{}};
  std::vector<CsvField> fields;
  for (const DbValue& v : *row) fields.push_back(FormatValue(v));
  return {ExperimentFile().name, Header(ExperimentFile()) + CsvLine(fields), 1};
}

std::vector<FileText> CellFiles(const std::vector<CellResults>& cells) {
  FileText cell_rows{CellsFile().name, Header(CellsFile())}, curve{CurveFile().name, Header(CurveFile())},
      eval{EvalEpisodesFile().name, Header(EvalEpisodesFile())},
      train{TrainIntervalsFile().name, Header(TrainIntervalsFile())};
  for (size_t i = 0; i < cells.size(); ++i) {
    cell_rows.text += CellLine(i, cells[i]);
    cell_rows.rows += 1;
    AddRows(i, cells[i].curve, &curve);
    AddRows(i, cells[i].eval_episodes, &eval);
    AddRows(i, cells[i].train_intervals, &train);
  }
  return {cell_rows, curve, eval, train, MetricsFile(cells)};
}

FileText ManifestText(const Grid& grid, size_t cells, const std::vector<FileText>& files) {
  std::string text = Header(ManifestFile());
  text += CsvLine({"format_version", std::to_string(kResultsFormatVersion)});
  text += CsvLine({"grid", grid.name});
  text += CsvLine({"budget", grid.budget_name});
  text += CsvLine({"cells", std::to_string(cells)});
  for (const FileText& f : files) text += CsvLine({"rows." + f.name, std::to_string(f.rows)});
  return {ManifestFile().name, text};
}

DbValue FirstRegistration(Store& store, const std::string& id) {
  Stmt q(store.db(), "SELECT MIN(registered_at) FROM experiment_cells WHERE cell_id = ?1");
  q.Bind(1, id);
  if (!q.Step() || q.IsNull(0)) return std::monostate{};
  return q.Double(0);
}

// Every file beside its final name first, then renamed, so that a failed export leaves the old files whole.
void WriteFiles(const fs::path& dir, const std::vector<FileText>& files) {
  fs::create_directories(dir);
  for (const FileText& f : files) {
    const fs::path tmp = dir / (f.name + ".tmp");
    std::ofstream out(tmp, std::ios::binary);
    out << f.text;
    out.close();
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  }
  for (const FileText& f : files) fs::rename(dir / (f.name + ".tmp"), dir / f.name);
}

}  // namespace

ExportSummary ExportGridResults(Store& store, const Grid& grid, const std::string& dir) {
  ExportSummary summary;
  std::vector<CellResults> cells;
  for (const Cell& cell : grid.cells) {
    std::optional<CellResults> c = ReadCellResults(store, grid.name, cell.id);
    if (!c) {
      summary.not_stored += 1;
      continue;
    }
    // A cell another grid ran and registered is this grid's too (its id is one of the grid's: `table` and `plot`
    // read it); it travels with the grid's position and its first registration's time.
    if (c->membership.empty()) c->membership = {static_cast<int64_t>(cell.index), FirstRegistration(store, cell.id)};
    summary.running += c->status() == "running";
    cells.push_back(std::move(*c));
  }
  if (cells.empty())
    throw UsageError(fmt::format("export: none of the {} cells of grid '{}' (budget {}) is stored in {} (run it first, "
                                 "or pass the --budget it ran at)",
                                 grid.cells.size(), grid.name, grid.budget_name, store.path()));
  std::vector<FileText> files = {ExperimentText(store, grid)};
  for (FileText& f : CellFiles(cells)) files.push_back(std::move(f));
  files.push_back(ManifestText(grid, cells.size(), files));
  WriteFiles(dir, files);
  summary.cells = static_cast<int>(cells.size());
  for (const FileText& f : files) {
    summary.rows[f.name] = f.rows;
    summary.bytes[f.name] = static_cast<int64_t>(f.text.size());
  }
  return summary;
}

}  // namespace harness

// `psl-harness export`: with a GRID, the grid's current cells as the committed-results CSV folder
// (store/export_csv.h); without one, the store's tables as CSV files (RFC 4180 quoting), one file per table.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

#include "harness/cli/cli.h"
#include "harness/grid/grid.h"
#include "harness/store/csv.h"
#include "harness/store/export_csv.h"
#include "harness/store/store.h"

namespace harness::cli {
namespace {

const std::vector<std::string> kTables = {"experiments", "experiment_cells", "cells", "curve", "episodes", "metrics"};

struct ExportArgs {
  std::string grid;
  std::optional<std::string> budget;
  std::string db = "results/psl.db";
  std::vector<std::string> tables;
  std::string out;
};

int64_t ExportTable(Store& store, const std::string& table, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
  Stmt q(store.db(), fmt::format("SELECT * FROM {}", table));
  const int n = q.ColumnCount();
  std::vector<CsvField> fields;
  for (int i = 0; i < n; ++i) fields.push_back(q.ColumnName(i));
  out << CsvLine(fields);
  int64_t rows = 0;
  while (q.Step()) {
    fields.clear();
    for (int i = 0; i < n; ++i) fields.push_back(q.IsNull(i) ? CsvField() : CsvField(q.Text(i)));
    out << CsvLine(fields);
    rows += 1;
  }
  return rows;
}

void ExportGrid(const ExportArgs& a) {
  if (!a.tables.empty())
    throw UsageError("export: --table dumps whole tables of the store and takes no GRID (drop one or the other)");
  const Grid grid = LoadGrid(a.grid, a.budget);
  Store store = Store::OpenReadOnly(a.db);
  store.RequireCurrentSchema();
  const std::string dir = a.out.empty() ? "results/measured/" + grid.name : a.out;
  const ExportSummary s = ExportGridResults(store, grid, dir);
  int64_t bytes = 0;
  for (const auto& [file, size] : s.bytes) bytes += size;
  fmt::print("export {} (budget {}): {} cells -> {}/ ({:.1f} kB)\n", grid.name, grid.budget_name, s.cells, dir,
             bytes / 1e3);
  for (const auto& [file, rows] : s.rows) fmt::print("  {}: {} rows, {:.1f} kB\n", file, rows, s.bytes.at(file) / 1e3);
  if (s.not_stored > 0) fmt::print("  {} of the grid's {} cells are not stored (never run): not in the folder\n",
                                   s.not_stored, grid.cells.size());
  if (s.running > 0) fmt::print("  warning: {} cells are running; their results in the folder are partial\n", s.running);
}

void Export(const ExportArgs& a) {
  if (!a.grid.empty()) return ExportGrid(a);
  for (const std::string& t : a.tables)
    if (std::find(kTables.begin(), kTables.end(), t) == kTables.end())
      throw UsageError(fmt::format("export: unknown table '{}' (tables: experiments, experiment_cells, cells, curve, "
                                   "episodes, metrics)", t));
  Store store = Store::OpenReadOnly(a.db);
  store.RequireCurrentSchema();
  const std::filesystem::path dir =
      a.out.empty() ? std::filesystem::path(a.db).parent_path() / "export" : std::filesystem::path(a.out);
  std::filesystem::create_directories(dir);
  for (const std::string& t : a.tables.empty() ? kTables : a.tables) {
    const std::filesystem::path file = dir / (t + ".csv");
    const int64_t rows = ExportTable(store, t, file);
    fmt::print("{}: {} rows -> {}\n", t, rows, file.string());
  }
}

}  // namespace

void AddExportCommand(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export", "GRID: the grid's cells as the committed-results CSV folder; no GRID: the store's tables as CSV");
  cmd->add_option("grid", a->grid, "grid file (e.g. experiments/table2.yaml); omit to dump whole tables");
  cmd->add_option("--budget", a->budget, "with GRID: the budget it ran at (default: the grid's own)");
  cmd->add_option("--db", a->db, "SQLite database")->capture_default_str();
  cmd->add_option("--table", a->tables, "without GRID: table to export (repeatable; default: all)");
  cmd->add_option("--out", a->out,
                  "output directory (default: with GRID results/measured/<grid name>/, else export/ next to the database)");
  cmd->callback([a] { Export(*a); });
}

}  // namespace harness::cli

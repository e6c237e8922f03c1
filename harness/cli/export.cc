// `psl-harness export`: the store's tables as CSV files (RFC 4180 quoting), one file per table.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "harness/cli/cli.h"
#include "harness/store/store.h"

namespace harness::cli {
namespace {

const std::vector<std::string> kTables = {"experiments", "experiment_cells", "cells", "curve", "episodes", "metrics"};

struct ExportArgs {
  std::string db = "results/psl.db";
  std::vector<std::string> tables;
  std::string out;
};

std::string CsvField(const char* text) {
  if (!text) return "";
  const std::string s(text);
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

int64_t ExportTable(Store& store, const std::string& table, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
  Stmt q(store.db(), fmt::format("SELECT * FROM {}", table));
  const int n = q.ColumnCount();
  for (int i = 0; i < n; ++i) out << (i ? "," : "") << CsvField(q.ColumnName(i).c_str());
  out << '\n';
  int64_t rows = 0;
  while (q.Step()) {
    for (int i = 0; i < n; ++i) {
      const std::string v = q.IsNull(i) ? "" : q.Text(i);
      out << (i ? "," : "") << CsvField(q.IsNull(i) ? nullptr : v.c_str());
    }
    out << '\n';
    rows += 1;
  }
  return rows;
}

void Export(const ExportArgs& a) {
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
  CLI::App* cmd = app.add_subcommand("export", "write the store's tables as CSV");
  cmd->add_option("--db", a->db, "SQLite database")->capture_default_str();
  cmd->add_option("--table", a->tables, "table to export (repeatable; default: all)");
  cmd->add_option("--out", a->out, "output directory (default: export/ next to the database)");
  cmd->callback([a] { Export(*a); });
}

}  // namespace harness::cli

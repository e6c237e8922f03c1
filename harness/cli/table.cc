// `psl-harness table GRID`: the paper's table layout with our results beside the paper's numbers.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "harness/cli/cli.h"
#include "harness/grid/grid.h"
#include "harness/report/format.h"
#include "harness/report/paper.h"
#include "harness/report/stored_cells.h"
#include "harness/report/table.h"

namespace harness::cli {
namespace {

struct TableArgs {
  std::string grid;
  std::string format = "md";
  std::string db = "results/psl.db";
  std::string out;
  std::optional<std::string> budget;
  bool show_max = false;
  std::vector<std::string> paper;
  std::string paper_dir = DefaultPaperDir();
};


void WriteOut(const std::string& path, const std::string& text) {
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream out(path);
  out << text;
  if (!out) throw UsageError(fmt::format("--out: cannot write {}", path));
  std::printf("table: wrote %s\n", path.c_str());
}

void RunTable(const TableArgs& args) {
  TableFormat format = ParseTableFormat(args.format);
  ResultTable table = TableFromStore(LoadGrid(args.grid, args.budget), args.db, args.paper, args.paper_dir);
  std::string text = RenderTable(table, format, TableOptions{args.show_max});
  if (args.out.empty())
    std::fputs(text.c_str(), stdout);
  else
    WriteOut(args.out, text);
}

}  // namespace

ResultTable TableFromStore(const Grid& grid, const std::string& db, const std::vector<std::string>& paper_files,
                           const std::string& paper_dir) {
  std::vector<StoredCell> stored;
  std::vector<std::string> ids;
  for (const Cell& c : grid.cells) ids.push_back(c.id);
  if (std::filesystem::exists(db))
    stored = LoadStoredCells(db, grid.name, ids);
  else
    std::fprintf(stderr, "%s does not exist yet; showing the grid with no results\n", db.c_str());
  std::vector<PaperTable> paper;
  if (paper_files.empty()) paper = PaperTablesForGrid(paper_dir, grid.name);
  for (const std::string& path : paper_files) paper.push_back(LoadPaperTable(path));
  ResultTable table = BuildTable(grid, stored, paper);
  MarkPaperMethods(PaperMethods(paper_dir), &table.settings);
  return table;
}

void AddTableCommand(CLI::App& app) {
  auto args = std::make_shared<TableArgs>();
  CLI::App* cmd = app.add_subcommand(
      "table", "the paper's table for GRID: our success rate (mean of the last 3 evaluations, mean ± std over seeds) beside the paper's");
  cmd->add_option("grid", args->grid, "grid file, e.g. experiments/table2.yaml")->required();
  cmd->add_option("--format", args->format, "md | csv | latex")->capture_default_str();
  cmd->add_option("--db", args->db, "SQLite store")->capture_default_str();
  cmd->add_option("--out", args->out, "write to this file instead of stdout");
  cmd->add_option("--budget", args->budget, "the budget the grid ran at (default: the grid's own)");
  cmd->add_flag("--max", args->show_max, "add the maximum over evaluation points (what the official code logs)");
  cmd->add_option("--paper", args->paper,
                  "paper CSV(s) to show (default: the files in --paper-dir whose '# grids:' line names the grid)");
  cmd->add_option("--paper-dir", args->paper_dir, "directory of the paper CSVs")->capture_default_str();
  cmd->callback([args] { RunTable(*args); });
}

}  // namespace harness::cli

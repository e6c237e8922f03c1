// `psl-harness import DIR`: loads a folder written by `psl-harness export GRID` into a store (store/import_csv.h).
// The folder is read and checked whole before the store is opened; the store is written in one transaction.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <memory>

#include "harness/cli/cli.h"
#include "harness/store/import_csv.h"
#include "harness/store/store.h"

namespace harness::cli {
namespace {

struct ImportArgs {
  std::string dir;
  std::string db = "results/psl.db";
};

void Import(const ImportArgs& a) {
  const ResultsFolder folder = ReadResultsFolder(a.dir);
  Store store = Store::Open(a.db);
  store.Migrate();
  const ImportSummary s = ImportResults(store, folder);
  fmt::print("import {} (grid {}, budget {}) -> {}: {} cells, {} new, {} replaced (unfinished in the store), {} "
             "unchanged{}\n",
             a.dir, folder.grid, folder.budget, a.db, folder.cells.size(), s.added, s.replaced, s.unchanged,
             s.experiment_added ? "" : "; the store's experiment row was kept");
  if (!folder.stale.empty())
    fmt::print("warning: {} cells were recorded by a build whose methods or tasks differ from this one; they are "
               "imported, but `table` lists them as stale (check out their code version to read them as they ran):\n"
               "  {}\n",
               folder.stale.size(), fmt::join(folder.stale, "\n  "));
}

}  // namespace

void AddImportCommand(CLI::App& app) {
  auto a = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand("import", "load a results folder written by `export GRID` into a store");
  cmd->add_option("dir", a->dir, "folder, e.g. results/measured/table2")->required();
  cmd->add_option("--db", a->db, "SQLite database (created when missing)")->capture_default_str();
  cmd->callback([a] { Import(*a); });
}

}  // namespace harness::cli

#include "harness/report/stored_cells.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <filesystem>
#include <map>
#include <memory>

#include "harness/api/errors.h"

namespace harness {
namespace {

using Db = std::unique_ptr<sqlite3, decltype(&sqlite3_close)>;
using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

Db OpenReadOnly(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw UsageError(fmt::format("{}: no such database (run the grid first: psl-harness run GRID --db {})", path,
                                 path));
  sqlite3* raw = nullptr;
  int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  Db db(raw, &sqlite3_close);
  if (rc != SQLITE_OK) throw UsageError(fmt::format("{}: cannot open: {}", path, sqlite3_errmsg(raw)));
  sqlite3_busy_timeout(raw, 10000);  // a running grid may hold the write lock
  return db;
}

// The cells a report reads: those registered under the experiment (?1) and those whose ids the grid expands to
// (?2, a JSON array), which another grid may have run.
constexpr const char* kCellsOfReport =
    "(SELECT cell_id FROM experiment_cells WHERE experiment = ?1 UNION SELECT value FROM json_each(?2))";

// `sql` with {cells} replaced by kCellsOfReport, bound to the experiment and the ids.
Statement Prepare(sqlite3* db, const std::string& path, const std::string& sql, const std::string& experiment,
                  const std::string& ids_json) {
  const std::string text = fmt::format(fmt::runtime(sql), fmt::arg("cells", kCellsOfReport));
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, text.c_str(), -1, &raw, nullptr) != SQLITE_OK)
    throw UsageError(fmt::format("{}: not a psl-harness store ({})", path, sqlite3_errmsg(db)));
  Statement stmt(raw, &sqlite3_finalize);
  sqlite3_bind_text(raw, 1, experiment.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(raw, 2, ids_json.c_str(), -1, SQLITE_TRANSIENT);
  return stmt;
}

std::string Text(sqlite3_stmt* stmt, int col) {
  const unsigned char* text = sqlite3_column_text(stmt, col);
  return text ? reinterpret_cast<const char*>(text) : "";
}

void Finish(int rc, sqlite3* db, const std::string& path) {
  if (rc != SQLITE_DONE) throw std::runtime_error(fmt::format("{}: read failed: {}", path, sqlite3_errmsg(db)));
}

}  // namespace

std::vector<StoredCell> LoadStoredCells(const std::string& db_path, const std::string& experiment,
                                        const std::vector<std::string>& grid_ids) {
  Db db = OpenReadOnly(db_path);
  const std::string ids = nlohmann::json(grid_ids).dump();
  Statement cells = Prepare(db.get(), db_path,
                            "SELECT c.id, c.method, c.task, c.seed, c.status, c.config FROM cells c "
                            "WHERE c.id IN {cells} ORDER BY (SELECT e.cell_index FROM experiment_cells e "
                            "WHERE e.experiment = ?1 AND e.cell_id = c.id) NULLS LAST, c.id",
                            experiment, ids);
  std::vector<StoredCell> out;
  std::map<std::string, size_t> index;
  int rc;
  while ((rc = sqlite3_step(cells.get())) == SQLITE_ROW) {
    StoredCell c;
    c.id = Text(cells.get(), 0);
    c.method = Text(cells.get(), 1);
    c.task = Text(cells.get(), 2);
    c.seed = static_cast<uint64_t>(sqlite3_column_int64(cells.get(), 3));
    c.status = Text(cells.get(), 4);
    c.config = nlohmann::json::parse(Text(cells.get(), 5), nullptr, /*allow_exceptions=*/false);
    if (c.config.is_object() && c.config.contains("budget") && c.config["budget"].contains("name"))
      c.budget = c.config["budget"]["name"].get<std::string>();
    index[c.id] = out.size();
    out.push_back(std::move(c));
  }
  Finish(rc, db.get(), db_path);
  Statement curve = Prepare(db.get(), db_path,
                            "SELECT k.cell_id, k.episodes, k.success_rate FROM curve k "
                            "WHERE k.cell_id IN {cells} ORDER BY k.cell_id, k.episodes",
                            experiment, ids);
  while ((rc = sqlite3_step(curve.get())) == SQLITE_ROW) {
    auto it = index.find(Text(curve.get(), 0));
    if (it == index.end()) continue;
    out[it->second].curve.push_back({sqlite3_column_int64(curve.get(), 1), sqlite3_column_double(curve.get(), 2)});
  }
  Finish(rc, db.get(), db_path);
  // Expected failures (why an episode failed) and the evaluation episodes they are counted against.
  Statement failures = Prepare(db.get(), db_path,
                               "SELECT m.cell_id, substr(m.key, 6), SUM(m.value) FROM metrics m "
                               "WHERE m.cell_id IN {cells} AND m.key LIKE 'fail.%' GROUP BY m.cell_id, m.key",
                               experiment, ids);
  while ((rc = sqlite3_step(failures.get())) == SQLITE_ROW) {
    auto it = index.find(Text(failures.get(), 0));
    if (it != index.end()) out[it->second].failures[Text(failures.get(), 1)] = sqlite3_column_double(failures.get(), 2);
  }
  Finish(rc, db.get(), db_path);
  Statement evals = Prepare(db.get(), db_path,
                            "SELECT p.cell_id, COUNT(*) FROM episodes p "
                            "WHERE p.cell_id IN {cells} AND p.phase = 'eval' GROUP BY p.cell_id",
                            experiment, ids);
  while ((rc = sqlite3_step(evals.get())) == SQLITE_ROW) {
    auto it = index.find(Text(evals.get(), 0));
    if (it != index.end()) out[it->second].eval_episodes = sqlite3_column_int64(evals.get(), 1);
  }
  Finish(rc, db.get(), db_path);
  return out;
}

}  // namespace harness

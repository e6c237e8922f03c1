// Schema history. Each entry migrates from version i to i + 1 and runs in one BEGIN IMMEDIATE transaction, so
// a crash mid-migration leaves the previous version intact and two launchers never migrate at once. A fresh
// database goes through the same steps, so fresh and migrated files have identical layouts.
//   v1: the first layout: a cell belonged to exactly one grid (cells.experiment + cells.cell_index), no
//       liveness heartbeat, no code version, no stage counts on curve points, no eval point on episodes.
//   v2: a cell may belong to several grids (experiment_cells keeps every cell ever registered under an
//       experiment name, e.g. at several budgets; registered_at tells the latest registration apart),
//       heartbeat + code_version on cells, curve.stages_mean, episodes.at_episode; column order as in
//       harness/README.md, "Store".
//   v3: Slurm submissions (slurm_jobs: one row per sbatch array, with the results directory its shards go to;
//       slurm_tasks: which cell each array task runs), for `collect`, `status` and the resume rule of
//       `run --backend slurm`.
#include <fmt/format.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "harness/store/store.h"

namespace harness {
namespace {

const char* kToV1 = R"sql(
CREATE TABLE schema_version(version INTEGER NOT NULL);
INSERT INTO schema_version(version) VALUES (0);
CREATE TABLE experiments(name TEXT PRIMARY KEY, description TEXT, grid_path TEXT, budget TEXT, grid_yaml TEXT,
                         created_at REAL);
CREATE TABLE cells(id TEXT PRIMARY KEY, experiment TEXT, cell_index INTEGER, method TEXT, task TEXT, seed INTEGER,
                   config TEXT, status TEXT NOT NULL DEFAULT 'pending', attempts INTEGER NOT NULL DEFAULT 0,
                   error TEXT, host TEXT, pid INTEGER, started_at REAL, ended_at REAL);
CREATE TABLE curve(cell_id TEXT NOT NULL, episodes INTEGER NOT NULL, env_steps INTEGER, wall_s REAL,
                   success_rate REAL, return_mean REAL, n_eval INTEGER, PRIMARY KEY(cell_id, episodes));
CREATE TABLE episodes(cell_id TEXT NOT NULL, phase TEXT NOT NULL, ep_index INTEGER NOT NULL, success INTEGER,
                      ep_return REAL, length INTEGER, stages_completed INTEGER,
                      PRIMARY KEY(cell_id, phase, ep_index));
CREATE TABLE metrics(cell_id TEXT NOT NULL, key TEXT NOT NULL, step INTEGER NOT NULL, value REAL,
                     PRIMARY KEY(cell_id, key, step));
)sql";

// Tables whose column order changes are rebuilt (create new, copy, drop, rename), which SQLite recommends over
// ALTER TABLE for anything beyond adding a column.
const char* kToV2 = R"sql(
CREATE TABLE experiment_cells(experiment TEXT NOT NULL, cell_id TEXT NOT NULL, cell_index INTEGER NOT NULL,
                              registered_at REAL, PRIMARY KEY(experiment, cell_id));
INSERT INTO experiment_cells(experiment, cell_id, cell_index, registered_at)
  SELECT experiment, id, COALESCE(cell_index, 0), COALESCE(started_at, 0) FROM cells WHERE experiment IS NOT NULL;
CREATE INDEX experiment_cells_by_index ON experiment_cells(experiment, cell_index);

CREATE TABLE cells_v2(id TEXT PRIMARY KEY, experiment TEXT, method TEXT, task TEXT, seed INTEGER, config TEXT,
                      status TEXT NOT NULL DEFAULT 'pending', attempts INTEGER NOT NULL DEFAULT 0, error TEXT,
                      host TEXT, pid INTEGER, heartbeat REAL, started_at REAL, ended_at REAL, code_version TEXT);
INSERT INTO cells_v2(id, experiment, method, task, seed, config, status, attempts, error, host, pid, heartbeat,
                     started_at, ended_at, code_version)
  SELECT id, experiment, method, task, seed, config, status, attempts, error, host, pid, NULL, started_at,
         ended_at, 'unknown' FROM cells;
DROP TABLE cells;
ALTER TABLE cells_v2 RENAME TO cells;
CREATE INDEX cells_by_status ON cells(status);

CREATE TABLE curve_v2(cell_id TEXT NOT NULL, episodes INTEGER NOT NULL, env_steps INTEGER, wall_s REAL,
                      success_rate REAL, return_mean REAL, stages_mean REAL, n_eval INTEGER,
                      PRIMARY KEY(cell_id, episodes));
INSERT INTO curve_v2(cell_id, episodes, env_steps, wall_s, success_rate, return_mean, stages_mean, n_eval)
  SELECT cell_id, episodes, env_steps, wall_s, success_rate, return_mean, 0, n_eval FROM curve;
DROP TABLE curve;
ALTER TABLE curve_v2 RENAME TO curve;

CREATE TABLE episodes_v2(cell_id TEXT NOT NULL, phase TEXT NOT NULL, ep_index INTEGER NOT NULL, at_episode INTEGER,
                         success INTEGER, ep_return REAL, length INTEGER, stages_completed INTEGER,
                         PRIMARY KEY(cell_id, phase, ep_index));
INSERT INTO episodes_v2(cell_id, phase, ep_index, at_episode, success, ep_return, length, stages_completed)
  SELECT cell_id, phase, ep_index, 0, success, ep_return, length, stages_completed FROM episodes;
DROP TABLE episodes;
ALTER TABLE episodes_v2 RENAME TO episodes;
)sql";

const char* kToV3 = R"sql(
CREATE TABLE slurm_jobs(job_id TEXT PRIMARY KEY, experiment TEXT NOT NULL, results_dir TEXT NOT NULL,
                        n_tasks INTEGER NOT NULL, script_path TEXT, submitted_at REAL);
CREATE TABLE slurm_tasks(job_id TEXT NOT NULL, task_id INTEGER NOT NULL, cell_id TEXT NOT NULL,
                         PRIMARY KEY(job_id, task_id));
CREATE INDEX slurm_tasks_by_cell ON slurm_tasks(cell_id);
)sql";

const std::vector<const char*>& Migrations() {
  static const std::vector<const char*> migrations = {kToV1, kToV2, kToV3};
  return migrations;
}

bool HasTable(Store& store, const char* name) {
  Stmt q(store.db(), "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  q.Bind(1, name);
  return q.Step();
}

}  // namespace

int CurrentSchemaVersion() { return static_cast<int>(Migrations().size()); }

int Store::SchemaVersion() {
  if (!HasTable(*this, "schema_version")) {
    Stmt any(db_, "SELECT name FROM sqlite_master WHERE type = 'table' LIMIT 1");
    if (any.Step())
      throw std::runtime_error(fmt::format("{} is not a psl-harness database (it has table '{}' but no schema_version)",
                                           path_, any.Text(0)));
    return 0;
  }
  Stmt q(db_, "SELECT version FROM schema_version");
  return q.Step() ? static_cast<int>(q.Int(0)) : 0;
}

void Store::Migrate(int target) {
  if (target < 0) target = CurrentSchemaVersion();
  for (;;) {
    WriteTxn txn(*this);  // re-read the version under the write lock: another launcher may have migrated
    const int version = SchemaVersion();
    if (version > CurrentSchemaVersion())
      throw std::runtime_error(fmt::format("{} has schema v{}, newer than this psl-harness (v{}); rebuild it",
                                           path_, version, CurrentSchemaVersion()));
    if (version >= target) return;
    Exec(Migrations()[version]);
    Exec(fmt::format("UPDATE schema_version SET version = {}", version + 1));
    txn.Commit();
  }
}

void Store::RequireCurrentSchema() {
  const int version = SchemaVersion();
  if (version != CurrentSchemaVersion())
    throw std::runtime_error(fmt::format("{} has schema v{} but this psl-harness needs v{}; run `psl-harness run` "
                                         "(the launcher migrates) first",
                                         path_, version, CurrentSchemaVersion()));
}

}  // namespace harness

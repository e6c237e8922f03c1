#include "harness/store/cells.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace harness {
namespace {

constexpr const char* kCellColumns =
    "id, experiment, method, task, seed, config, status, attempts, error, host, pid, heartbeat, started_at, "
    "ended_at, code_version";

CellRow ReadRow(const Stmt& q) {
  CellRow r;
  r.id = q.Text(0);
  r.experiment = q.Text(1);
  r.method = q.Text(2);
  r.task = q.Text(3);
  r.seed = q.Int(4);
  r.config = q.Text(5);
  r.status = q.Text(6);
  r.attempts = q.Int(7);
  r.error = q.Text(8);
  r.host = q.Text(9);
  r.pid = q.Int(10);
  r.heartbeat = q.Double(11);
  r.started_at = q.Double(12);
  r.ended_at = q.Double(13);
  r.code_version = q.Text(14);
  return r;
}

// A live pid might be a recycled one; a psl-harness worker always has "worker" among its arguments.
bool PidIsWorker(int64_t pid) {
  if (pid <= 0) return false;
  if (kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
  std::ifstream in(fmt::format("/proc/{}/cmdline", pid), std::ios::binary);
  if (!in) return true;  // no /proc: trust kill()
  const std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return cmdline.find(std::string("worker") + '\0') != std::string::npos;
}

}  // namespace

std::string HostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

void RegisterGrid(Store& store, const Grid& grid) {
  WriteTxn txn(store);
  const double now = NowSeconds();
  Stmt exp(store.db(),
           "INSERT INTO experiments(name, description, grid_path, budget, grid_yaml, created_at) "
           "VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT(name) DO UPDATE SET description = excluded.description, "
           "grid_path = excluded.grid_path, budget = excluded.budget, grid_yaml = excluded.grid_yaml");
  exp.Bind(1, grid.name).Bind(2, grid.description).Bind(3, grid.path).Bind(4, grid.budget_name);
  exp.Bind(5, grid.yaml_text).Bind(6, now).Run();
  Stmt member(store.db(),
              "INSERT INTO experiment_cells(experiment, cell_id, cell_index, registered_at) VALUES (?, ?, ?, ?) "
              "ON CONFLICT(experiment, cell_id) DO UPDATE SET cell_index = excluded.cell_index, "
              "registered_at = excluded.registered_at");
  Stmt cell(store.db(),
            "INSERT INTO cells(id, experiment, method, task, seed, config, status, attempts) "
            "VALUES (?, ?, ?, ?, ?, ?, 'pending', 0) ON CONFLICT(id) DO NOTHING");
  for (const Cell& c : grid.cells) {
    member.Bind(1, grid.name).Bind(2, c.id).Bind(3, static_cast<int64_t>(c.index)).Bind(4, now).Run();
    cell.Bind(1, c.id).Bind(2, grid.name).Bind(3, c.method).Bind(4, c.task);
    cell.Bind(5, static_cast<int64_t>(c.seed)).Bind(6, c.config.dump()).Run();
  }
  txn.Commit();
}

std::optional<CellRow> LoadCell(Store& store, const std::string& id) {
  Stmt q(store.db(), fmt::format("SELECT {} FROM cells WHERE id = ?", kCellColumns));
  q.Bind(1, id);
  if (!q.Step()) return std::nullopt;
  return ReadRow(q);
}

std::vector<std::string> CellIdsStartingWith(Store& store, const std::string& prefix, int limit) {
  // substr instead of LIKE: an id prefix is matched literally (no wildcards) and case-sensitively.
  Stmt q(store.db(), "SELECT id FROM cells WHERE substr(id, 1, length(?1)) = ?1 ORDER BY id LIMIT ?2");
  q.Bind(1, prefix).Bind(2, limit);
  std::vector<std::string> ids;
  while (q.Step()) ids.push_back(q.Text(0));
  return ids;
}

std::optional<std::string> CellIdAt(Store& store, const std::string& experiment, int64_t index) {
  Stmt q(store.db(), "SELECT cell_id FROM experiment_cells WHERE experiment = ? AND cell_index = ? "
                     "ORDER BY registered_at DESC LIMIT 1");
  q.Bind(1, experiment).Bind(2, index);
  if (!q.Step()) return std::nullopt;
  return q.Text(0);
}

bool HolderAlive(const CellRow& row, double now, double stale_after_s) {
  if (row.status != "running") return false;
  if (row.host == HostName() && !PidIsWorker(row.pid)) return false;
  const double last_sign = row.heartbeat > 0 ? row.heartbeat : row.started_at;
  return now - last_sign < stale_after_s;
}

Claim ClaimCell(Store& store, const std::string& id, const std::string& code_version, double stale_after_s,
                int64_t* attempt) {
  WriteTxn txn(store);
  const std::optional<CellRow> row = LoadCell(store, id);
  if (!row) return Claim::kMissing;
  if (row->status == "done") return Claim::kAlreadyDone;
  const int64_t me = getpid();
  if (HolderAlive(*row, NowSeconds(), stale_after_s) && !(row->host == HostName() && row->pid == me))
    return Claim::kBusy;
  const double now = NowSeconds();
  Stmt q(store.db(),
         "UPDATE cells SET status = 'running', attempts = attempts + 1, error = NULL, host = ?, pid = ?, "
         "heartbeat = ?, started_at = ?, ended_at = NULL, code_version = ? WHERE id = ?");
  q.Bind(1, HostName()).Bind(2, me).Bind(3, now).Bind(4, now).Bind(5, code_version).Bind(6, id).Run();
  *attempt = row->attempts + 1;
  txn.Commit();
  return Claim::kClaimed;
}

bool FinishCell(Store& store, const std::string& id, int64_t pid, const std::string& status,
                const std::string& error) {
  WriteTxn txn(store);
  Stmt q(store.db(),
         "UPDATE cells SET status = ?, error = ?, ended_at = ? WHERE id = ? AND pid = ? AND host = ? "
         "AND status != 'done'");
  q.Bind(1, status);
  if (error.empty()) q.BindNull(2); else q.Bind(2, error);
  q.Bind(3, NowSeconds()).Bind(4, id).Bind(5, pid).Bind(6, HostName()).Run();
  const bool changed = store.Changes() > 0;
  txn.Commit();
  return changed;
}

bool FailUnclaimed(Store& store, const std::string& id, const std::string& error) {
  WriteTxn txn(store);
  Stmt q(store.db(),
         "UPDATE cells SET status = 'failed', attempts = attempts + 1, error = ?, ended_at = ? "
         "WHERE id = ? AND status NOT IN ('done', 'running')");
  q.Bind(1, error).Bind(2, NowSeconds()).Bind(3, id).Run();
  const bool changed = store.Changes() > 0;
  txn.Commit();
  return changed;
}

void TouchHeartbeat(Store& store, const std::string& id, int64_t pid) {
  WriteTxn txn(store);
  Stmt q(store.db(), "UPDATE cells SET heartbeat = ? WHERE id = ? AND pid = ? AND status = 'running'");
  q.Bind(1, NowSeconds()).Bind(2, id).Bind(3, pid).Run();
  txn.Commit();
}

void ResetCellResults(Store& store, const std::string& id) {
  WriteTxn txn(store);
  for (const char* table : {"curve", "episodes", "metrics"}) {
    Stmt q(store.db(), fmt::format("DELETE FROM {} WHERE cell_id = ?", table));
    q.Bind(1, id).Run();
  }
  Stmt q(store.db(), "UPDATE cells SET status = 'pending', attempts = 0, error = NULL, ended_at = NULL WHERE id = ?");
  q.Bind(1, id).Run();
  txn.Commit();
}

std::string CheckpointDirFor(const std::string& db_path, const std::string& id) {
  return (std::filesystem::path(db_path).parent_path() / "checkpoints" / id).string();
}

std::string LogPathFor(const std::string& db_path, const std::string& id) {
  return (std::filesystem::path(db_path).parent_path() / "logs" / (id + ".log")).string();
}

}  // namespace harness

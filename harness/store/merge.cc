#include "harness/store/merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "harness/store/cells.h"
#include "harness/store/shard.h"

namespace harness {
namespace {

// One table of results: its key columns (cell_id first) and value columns.
struct ResultTable {
  const char* name;
  std::vector<const char*> keys;
  std::vector<const char*> values;
};

const std::vector<ResultTable>& ResultTables() {
  static const std::vector<ResultTable> tables = {
      {"curve", {"cell_id", "episodes"}, {"env_steps", "wall_s", "success_rate", "return_mean", "stages_mean", "n_eval"}},
      {"episodes", {"cell_id", "phase", "ep_index"}, {"at_episode", "success", "ep_return", "length", "stages_completed"}},
      {"metrics", {"cell_id", "key", "step"}, {"value"}},
  };
  return tables;
}

std::string Join(const std::vector<const char*>& names, const std::string& prefix = "") {
  std::string out;
  for (const char* n : names) out += fmt::format("{}{}{}", out.empty() ? "" : ", ", prefix, n);
  return out;
}

// INSERT ... SELECT from the attached shard, updating a stored row only when some value differs, so that
// sqlite3_changes counts real changes and a repeated merge counts none.
std::string UpsertSql(const ResultTable& t) {
  std::vector<const char*> all = t.keys;
  all.insert(all.end(), t.values.begin(), t.values.end());
  std::string set;
  for (const char* v : t.values) set += fmt::format("{}{} = excluded.{}", set.empty() ? "" : ", ", v, v);
  return fmt::format(
      "INSERT INTO main.{0}({1}) SELECT {1} FROM shard.{0} WHERE cell_id = ? ON CONFLICT({2}) DO UPDATE SET {3} "
      "WHERE ({4}) IS NOT ({5})",
      t.name, Join(all), Join(t.keys), set, Join(t.values, std::string(t.name) + "."), Join(t.values, "excluded."));
}

// What one attempt left behind.
struct Attempt {
  int64_t number = 0;
  std::optional<LiveState> live;
  bool alive = false;           // its worker runs now: its shard is not opened
  std::optional<CellRow> row;   // the shard's cells row, when the shard was read and merged
  std::string problem;          // why the shard could not be read ("" when read or alive)
};

int64_t MergeRows(Store& store, const std::string& path, const std::string& id) {
  Stmt attach(store.db(), "ATTACH DATABASE ? AS shard");
  attach.Bind(1, path).Run();
  int64_t changed = 0;
  try {
    WriteTxn txn(store);
    for (const ResultTable& t : ResultTables()) {
      Stmt q(store.db(), UpsertSql(t));
      q.Bind(1, id).Run();
      changed += store.Changes();
    }
    txn.Commit();
  } catch (...) {
    store.Exec("DETACH DATABASE shard");
    throw;
  }
  store.Exec("DETACH DATABASE shard");
  return changed;
}

bool SlurmSaysRunning(const LiveState& live, const MergeOptions& o) {
  if (live.slurm_job.empty() || !o.slurm_job_running) return true;
  return o.slurm_job_running(live.slurm_job);
}

Attempt ReadAttempt(Store& store, const std::string& dir, const std::string& id, int64_t number, bool latest,
                    const MergeOptions& o, MergeReport* report) {
  Attempt a;
  a.number = number;
  a.live = ReadLive(ShardLivePath(dir, id, number));
  a.alive = latest && a.live && a.live->status == "running" &&
            LiveHolderAlive(*a.live, NowSeconds(), o.stale_after_s) && SlurmSaysRunning(*a.live, o);
  if (a.alive) return a;
  const std::string path = ShardDbPath(dir, id, number);
  if (!std::filesystem::exists(path) && a.live && a.live->status == "running") return a;  // died before writing
  a.row = ReadShardRow(path, id, &a.problem);
  if (!a.row) {
    report->problems.push_back({id, number, path, a.problem, latest});
    return a;
  }
  report->rows_changed += MergeRows(store, path, id);
  report->attempts_read += 1;
  return a;
}

// The cells row the latest attempt implies, starting from the stored one. `lost` names an earlier attempt the
// latest one built on whose shard cannot be read ("" when none).
CellRow MergedRow(const CellRow& stored, const Attempt& a, const std::string& lost, const std::string& dir,
                  MergeReport* report) {
  CellRow r = stored;
  r.attempts = std::max(stored.attempts, a.number);
  if (a.alive) {
    r.status = "running";
    r.error.clear();
    r.host = a.live->host;
    r.pid = a.live->pid;
    r.heartbeat = a.live->heartbeat;
    r.started_at = a.live->started_at;
    r.ended_at = 0;
    report->running += 1;
    return r;
  }
  if (!a.row && a.problem.empty()) {
    r.status = "interrupted";
    r.error = fmt::format("attempt {} died before it created its shard; the next run reruns the cell", a.number);
    return r;
  }
  if (!a.row) {
    r.status = "interrupted";
    r.error = fmt::format("attempt {}: shard {} was not merged: {}; the next run reruns the cell", a.number,
                          ShardDbPath(dir, stored.id, a.number), a.problem);
    return r;
  }
  r.status = a.row->status;
  r.error = a.row->error;
  r.host = a.row->host;
  r.pid = a.row->pid;
  r.heartbeat = a.live ? a.live->heartbeat : a.row->heartbeat;
  r.started_at = a.row->started_at;
  r.ended_at = a.row->ended_at;
  r.code_version = a.row->code_version;
  if (r.status == "done" && !lost.empty()) {
    r.status = "interrupted";
    r.error = fmt::format("attempt {} resumed from rows that are lost ({}); the next run starts the cell over",
                          a.number, lost);
  } else if (r.status == "running") {
    r.status = "interrupted";
    r.error = fmt::format("attempt {} ended without a final status (its worker was killed); its rows are merged and "
                          "the next run resumes it from its checkpoint", a.number);
    r.ended_at = r.heartbeat;
    report->killed += 1;
  }
  return r;
}

bool SameRow(const CellRow& a, const CellRow& b) {
  return a.status == b.status && a.attempts == b.attempts && a.error == b.error && a.host == b.host &&
         a.pid == b.pid && a.heartbeat == b.heartbeat && a.started_at == b.started_at && a.ended_at == b.ended_at &&
         a.code_version == b.code_version;
}

void WriteRow(Store& store, const CellRow& r) {
  WriteTxn txn(store);
  Stmt q(store.db(),
         "UPDATE cells SET status = ?, attempts = ?, error = ?, host = ?, pid = ?, heartbeat = ?, started_at = ?, "
         "ended_at = ?, code_version = ? WHERE id = ?");
  q.Bind(1, r.status).Bind(2, r.attempts);
  if (r.error.empty()) q.BindNull(3); else q.Bind(3, r.error);
  q.Bind(4, r.host).Bind(5, r.pid);
  if (r.heartbeat > 0) q.Bind(6, r.heartbeat); else q.BindNull(6);
  if (r.started_at > 0) q.Bind(7, r.started_at); else q.BindNull(7);
  if (r.ended_at > 0) q.Bind(8, r.ended_at); else q.BindNull(8);
  q.Bind(9, r.code_version).Bind(10, r.id).Run();
  txn.Commit();
}

void MergeCell(Store& store, const std::string& dir, const std::string& id, const MergeOptions& o,
               MergeReport* report) {
  const std::vector<int64_t> numbers = ShardAttempts(dir, id);
  if (numbers.empty()) return;
  const std::optional<CellRow> stored = LoadCell(store, id);
  if (!stored) return;
  report->cells_with_shards += 1;
  Attempt latest;
  const size_t problems_before = report->problems.size();
  std::string lost;  // the latest unreadable shard since the last attempt that started from nothing
  for (int64_t n : numbers) {
    latest = ReadAttempt(store, dir, id, n, n == numbers.back(), o, report);
    if (latest.live && latest.live->fresh_start) lost.clear();
    if (!latest.problem.empty()) lost = fmt::format("attempt {}: {}", n, latest.problem);
  }
  // A done cell stays done unless a newer attempt ran (e.g. its shard was damaged after it was merged).
  if (stored->status == "done" && latest.number <= stored->attempts) {
    for (size_t i = problems_before; i < report->problems.size(); ++i) report->problems[i].latest = false;
    return;
  }
  const CellRow merged = MergedRow(*stored, latest, lost, dir, report);
  if (SameRow(merged, *stored)) return;
  WriteRow(store, merged);
  report->cells_changed += 1;
}

}  // namespace

MergeReport MergeShards(Store& store, const std::string& dir, const std::vector<std::string>& cell_ids,
                        const MergeOptions& options) {
  MergeReport report;
  for (const std::string& id : cell_ids) MergeCell(store, dir, id, options, &report);
  return report;
}

}  // namespace harness

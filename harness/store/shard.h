// Results that are safe on a cluster: a results directory on a shared filesystem where every attempt of a
// cell writes its own small SQLite file (a shard), so no database is ever shared between nodes (WAL needs
// shared memory on one host, and file locks over NFS are unreliable). `collect` merges the shards into the
// main store (merge.h).
//
//   DIR/cells/<id>.json                 the cell to run: experiment, canonical config, attempts before (launcher)
//   DIR/shards/<id>/attempt-0001.db     one shard per attempt: the store's tables, one cells row (worker)
//   DIR/shards/<id>/attempt-0001.live   that attempt's liveness and final status, JSON, replaced atomically
//   DIR/checkpoints/<id>/               the cell's checkpoint, stable across attempts (as in the local store)
//   DIR/logs/<id>.log                   the worker's output, appended per attempt
//   DIR/slurm/                          batch scripts and Slurm's own per-task output
//
// Only the process that created a shard writes it, and a reader opens a shard only once its writer is gone
// (the .live file says it finished, or its holder is dead), so no two processes ever open one shard together.
// Every write of the worker is its own transaction in rollback-journal mode: a writer killed mid-write leaves
// the shard as it was before that write, and the next reader rolls the journal back.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/grid/grid.h"
#include "harness/store/cells.h"

namespace harness {

std::string ShardCellFile(const std::string& dir, const std::string& id);
std::string ShardDirOf(const std::string& dir, const std::string& id);
std::string ShardDbPath(const std::string& dir, const std::string& id, int64_t attempt);
std::string ShardLivePath(const std::string& dir, const std::string& id, int64_t attempt);
std::string ShardCheckpointDir(const std::string& dir, const std::string& id);
std::string ShardLogPath(const std::string& dir, const std::string& id);

// DIR/cells/<id>.json: what a task needs to run a cell without the main store.
struct CellFile {
  std::string experiment;      // the grid name (CellFromConfig needs it)
  nlohmann::json config;       // the canonical config; its sha256 is the id
  int64_t attempts_before = 0; // attempts the main store had counted when the cell was submitted
};
// Written to a temporary file and renamed, so a reader sees the old file or the new one.
void WriteCellFile(const std::string& dir, const Cell& cell, const std::string& experiment, int64_t attempts_before);
// Throws std::runtime_error naming the file when it is missing or not a cell file of `id`.
CellFile ReadCellFile(const std::string& dir, const std::string& id);

// The .live file of one attempt.
struct LiveState {
  std::string status;          // running | done | failed | interrupted
  std::string host;            // host of the worker
  int64_t pid = 0;             // pid of the worker
  std::string slurm_job;       // $SLURM_JOB_ID of the task ("" outside Slurm); a requeued task keeps it
  double started_at = 0;       // Unix s
  double heartbeat = 0;        // Unix s of the last sign of life
  double ended_at = 0;         // Unix s; 0 while running
  bool fresh_start = false;     // the attempt began with no checkpoint: earlier attempts' rows do not matter to it
};
void WriteLive(const std::string& path, const LiveState& live);   // temporary file + rename
std::optional<LiveState> ReadLive(const std::string& path);       // nullopt when missing or unreadable
// True while the attempt's worker looks alive (HolderAlive's rule: same host and a live worker pid, heartbeat
// younger than stale_after_s).
bool LiveHolderAlive(const LiveState& live, double now, double stale_after_s);

// The attempt numbers that have a .live or a .db file in DIR/shards/<id>/, ascending.
std::vector<int64_t> ShardAttempts(const std::string& dir, const std::string& id);

// Takes the next attempt number, max(existing attempts, attempts_before) + 1, by creating its .live file
// exclusively (two tasks never get the same number); the file says `running` for this process.
int64_t ClaimShardAttempt(const std::string& dir, const std::string& id, int64_t attempts_before,
                          const LiveState& live);

// Opens a shard (rollback journal, synchronous=FULL, exclusive locking: its one writer keeps the lock for the
// whole attempt and never shares the file). `create` makes a fresh one with the store's schema.
Store OpenShard(const std::string& path, bool create);

// Opens a finished (or dead) attempt's shard on its own, which rolls back the journal of a write its killed worker
// left half done, and checks it (SQLite quick_check, current schema, a cells row of `id`). Returns that row, or
// nullopt with `problem` saying why the shard cannot be used (missing, truncated, not a shard of `id`).
std::optional<CellRow> ReadShardRow(const std::string& path, const std::string& id, std::string* problem);

// Deletes a cell's shards and checkpoint (for --force).
void RemoveShards(const std::string& dir, const std::string& id);

}  // namespace harness

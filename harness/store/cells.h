// The experiments / experiment_cells / cells tables: registering a grid, reading cell rows, and the cell
// life cycle (pending -> running -> done | failed | interrupted). Only the process that claimed a cell
// (cells.pid) may finish it, so a launcher never overwrites a row that another worker owns now.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "harness/grid/grid.h"
#include "harness/store/store.h"

namespace harness {

// One row of `cells`.
struct CellRow {
  std::string id;
  std::string experiment;      // the grid that first created the row
  std::string method;
  std::string task;
  int64_t seed = 0;
  std::string config;          // canonical JSON (harness/grid/grid.h)
  std::string status;          // pending | running | done | failed | interrupted
  int64_t attempts = 0;        // attempts started so far (a retry or a resume adds one)
  std::string error;           // failure reason + stderr tail; "" when none
  std::string host;            // host of the process that claimed it
  int64_t pid = 0;             // pid of the worker that claimed it
  double heartbeat = 0;        // last liveness ping, Unix s (0: none)
  double started_at = 0;       // Unix s of the last claim
  double ended_at = 0;         // Unix s of the last finish (0: not finished)
  std::string code_version;    // `git describe --always --dirty` of the source tree that ran it
};

// Upserts the experiment row, inserts missing cells as pending, and adds this grid's cells to experiment_cells
// (index = expansion order, registered_at = now; cells registered before, e.g. at another budget, stay
// members), all in one transaction.
void RegisterGrid(Store& store, const Grid& grid);

std::optional<CellRow> LoadCell(Store& store, const std::string& id);
// Ids of the cells whose id starts with `prefix` (what status prints is the first 10 characters), at most `limit`.
std::vector<std::string> CellIdsStartingWith(Store& store, const std::string& prefix, int limit = 10);
// The cell at `index` of the latest registration of `experiment` (Slurm array addressing).
std::optional<std::string> CellIdAt(Store& store, const std::string& experiment, int64_t index);

// Default age (s) after which a `running` row with no fresh heartbeat belongs to a dead process. Workers
// heartbeat every 5 s, so 120 s tolerates long stalls of a loaded machine.
constexpr double kDefaultStaleAfterS = 120;

// True when the process holding a `running` row still looks alive: on this host its pid exists and is a
// psl-harness worker; on any host its heartbeat is younger than stale_after_s.
bool HolderAlive(const CellRow& row, double now, double stale_after_s);

enum class Claim { kClaimed, kAlreadyDone, kBusy, kMissing };
// Marks the cell running for this process (attempts + 1, host, pid, heartbeat, code_version), unless it is done
// or held by a live process. `attempt` receives the new attempt number.
Claim ClaimCell(Store& store, const std::string& id, const std::string& code_version, double stale_after_s,
                int64_t* attempt);

// Sets the final status of a cell claimed by `pid` (done | failed | interrupted) and its error text.
// Returns false when the row is no longer held by `pid` or is already done (nothing written): a done cell
// stays done even when its worker is killed on its way out.
bool FinishCell(Store& store, const std::string& id, int64_t pid, const std::string& status,
                const std::string& error);

// Marks a cell failed whose worker died before claiming it (exec failure, crash or timeout during start-up):
// counts the attempt, unless the row is done or running (then it is someone else's and nothing is written).
bool FailUnclaimed(Store& store, const std::string& id, const std::string& error);

// Heartbeat of the claimant `pid`.
void TouchHeartbeat(Store& store, const std::string& id, int64_t pid);

// For --force: deletes the cell's curve, episodes and metrics rows and makes it pending again.
void ResetCellResults(Store& store, const std::string& id);

// Where cell files live, next to the database: <db dir>/checkpoints/<id>/ and <db dir>/logs/<id>.log.
std::string CheckpointDirFor(const std::string& db_path, const std::string& id);
std::string LogPathFor(const std::string& db_path, const std::string& id);

std::string HostName();

}  // namespace harness

// The store in process: schema creation and migration, idempotent recorder writes, many writer processes on one
// file, and the claim/finish rules of the cell life cycle.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "harness/store/cells.h"
#include "harness/store/sqlite_recorder.h"
#include "harness/store/store.h"

namespace harness {
namespace {

std::string FreshDbPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / ("store_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return (dir / "psl.db").string();
}

int64_t Count(Store& store, const std::string& sql) {
  Stmt q(store.db(), sql);
  return q.Step() ? q.Int(0) : -1;
}

std::vector<std::string> Columns(Store& store, const std::string& table) {
  Stmt q(store.db(), "SELECT name FROM pragma_table_info(?) ORDER BY cid");
  q.Bind(1, table);
  std::vector<std::string> cols;
  while (q.Step()) cols.push_back(q.Text(0));
  return cols;
}

void InsertRunningCell(Store& store, const std::string& id, const std::string& host, int64_t pid, double heartbeat) {
  Stmt q(store.db(),
         "INSERT INTO cells(id, experiment, method, task, seed, config, status, attempts, host, pid, heartbeat, "
         "started_at) VALUES (?, 'e', 'random', 'RS-Lift', 0, '{}', 'running', 1, ?, ?, ?, ?)");
  q.Bind(1, id).Bind(2, host).Bind(3, pid).Bind(4, heartbeat).Bind(5, heartbeat).Run();
}

TEST(Store, FreshDatabaseHasTheDocumentedSchema) {
  Store store = Store::Open(FreshDbPath("fresh"));
  store.Migrate();
  EXPECT_EQ(store.SchemaVersion(), CurrentSchemaVersion());
  EXPECT_EQ(Columns(store, "cells"),
            (std::vector<std::string>{"id", "experiment", "method", "task", "seed", "config", "status", "attempts",
                                      "error", "host", "pid", "heartbeat", "started_at", "ended_at", "code_version"}));
  EXPECT_EQ(Columns(store, "curve"), (std::vector<std::string>{"cell_id", "episodes", "env_steps", "wall_s",
                                                                "success_rate", "return_mean", "stages_mean", "n_eval"}));
  EXPECT_EQ(Columns(store, "episodes"),
            (std::vector<std::string>{"cell_id", "phase", "ep_index", "at_episode", "success", "ep_return", "length",
                                      "stages_completed"}));
  EXPECT_EQ(Columns(store, "metrics"), (std::vector<std::string>{"cell_id", "key", "step", "value"}));
  Stmt mode(store.db(), "PRAGMA journal_mode");
  ASSERT_TRUE(mode.Step());
  EXPECT_EQ(mode.Text(0), "wal");
}

TEST(Store, MigratesAVersion1DatabaseKeepingItsRows) {
  const std::string path = FreshDbPath("v1");
  {
    Store store = Store::Open(path);
    store.Migrate(1);
    ASSERT_EQ(store.SchemaVersion(), 1);
    store.Exec(
        "INSERT INTO cells(id, experiment, cell_index, method, task, seed, config, status, attempts) VALUES "
        "('c0', 'old_grid', 0, 'random', 'RS-Lift', 0, '{}', 'done', 1), "
        "('c1', 'old_grid', 1, 'random', 'RS-Lift', 1, '{}', 'failed', 2);"
        "INSERT INTO curve(cell_id, episodes, env_steps, wall_s, success_rate, return_mean, n_eval) VALUES "
        "('c0', 0, 0, 1.5, 0.5, 2.0, 10), ('c0', 50, 900, 9.0, 0.7, 3.0, 10);"
        "INSERT INTO episodes(cell_id, phase, ep_index, success, ep_return, length, stages_completed) VALUES "
        "('c0', 'eval', 0, 1, 2.0, 25, 0);");
    EXPECT_THROW(store.RequireCurrentSchema(), std::runtime_error);  // a worker refuses an old file
  }
  Store store = Store::Open(path);
  store.Migrate();
  EXPECT_EQ(store.SchemaVersion(), CurrentSchemaVersion());
  EXPECT_EQ(Count(store, "SELECT COUNT(*) FROM cells"), 2);
  EXPECT_EQ(Count(store, "SELECT COUNT(*) FROM curve WHERE cell_id = 'c0' AND stages_mean = 0"), 2);
  EXPECT_EQ(Count(store, "SELECT cell_index FROM experiment_cells WHERE experiment = 'old_grid' AND cell_id = 'c1'"),
            1);
  EXPECT_EQ(Count(store, "SELECT attempts FROM cells WHERE id = 'c1'"), 2);
  EXPECT_EQ(Count(store, "SELECT COUNT(*) FROM episodes WHERE at_episode = 0"), 1);
  EXPECT_EQ(std::optional<std::string>("c1"), CellIdAt(store, "old_grid", 1));
  store.Migrate();  // a second launcher finds nothing to do
  EXPECT_EQ(store.SchemaVersion(), CurrentSchemaVersion());
}

TEST(Store, RefusesADatabaseFromANewerBinary) {
  Store store = Store::Open(FreshDbPath("newer"));
  store.Migrate();
  store.Exec("UPDATE schema_version SET version = 99");
  EXPECT_THROW(store.Migrate(), std::runtime_error);
}

TEST(Store, RecorderWritesAreIdempotent) {
  Store store = Store::Open(FreshDbPath("idempotent"));
  store.Migrate();
  std::atomic<bool> stop{false};
  SqliteRecorder rec(&store, "cell", "/tmp/unused", &stop);
  for (int repeat = 0; repeat < 2; ++repeat) {  // a resumed cell repeats what it did after its checkpoint
    rec.Curve({10, 250, 3.0, 0.5 + repeat, 1.0, 0.0, 2});
    rec.Episode({"eval", 4, 10, true, 1.0, 25, 0});
    rec.Episode({"train", 4, 0, false, 0.5, 25, 0});
    rec.Metric("fail.ik", 3, 1.0);
  }
  EXPECT_EQ(Count(store, "SELECT COUNT(*) FROM curve"), 1);
  EXPECT_EQ(Count(store, "SELECT COUNT(*) FROM episodes"), 2);
  EXPECT_EQ(Count(store, "SELECT COUNT(*) FROM metrics"), 1);
  EXPECT_EQ(Count(store, "SELECT CAST(success_rate * 10 AS INTEGER) FROM curve"), 15);  // the later write wins
}

TEST(Store, ManyWriterProcessesLoseNoRows) {
  const std::string path = FreshDbPath("writers");
  { Store::Open(path).Migrate(); }
  constexpr int kProcs = 4, kRows = 300;
  std::vector<pid_t> children;
  for (int p = 0; p < kProcs; ++p) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int rc = 0;
      try {
        Store store = Store::Open(path, false);
        std::atomic<bool> stop{false};
        SqliteRecorder rec(&store, "cell" + std::to_string(p), "/tmp/unused", &stop);
        for (int i = 0; i < kRows; ++i) {
          rec.Episode({"train", i, 0, i % 2 == 0, 1.0 * i, 25, 0});
          rec.Metric("time.step_s", i, 0.001 * i);
        }
      } catch (const std::exception& e) {
        fprintf(stderr, "writer %d: %s\n", p, e.what());
        rc = 1;
      }
      _exit(rc);
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer process failed";
  }
  Store store = Store::Open(path, false);
  EXPECT_EQ(Count(store, "SELECT COUNT(*) FROM episodes"), kProcs * kRows);
  EXPECT_EQ(Count(store, "SELECT COUNT(*) FROM metrics"), kProcs * kRows);
  EXPECT_EQ(Count(store, "SELECT COUNT(DISTINCT cell_id) FROM episodes"), kProcs);
}

TEST(Store, ClaimTakesOverOnlyCellsOfDeadProcesses) {
  Store store = Store::Open(FreshDbPath("claim"));
  store.Migrate();
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const double now = NowSeconds();
  InsertRunningCell(store, "dead_pid", HostName(), dead, now);
  InsertRunningCell(store, "other_host_fresh", "some-other-host", 12345, now);
  InsertRunningCell(store, "other_host_stale", "some-other-host", 12345, now - 10 * kDefaultStaleAfterS);
  int64_t attempt = 0;
  EXPECT_EQ(ClaimCell(store, "dead_pid", "v", kDefaultStaleAfterS, &attempt), Claim::kClaimed);
  EXPECT_EQ(attempt, 2);
  EXPECT_EQ(ClaimCell(store, "other_host_fresh", "v", kDefaultStaleAfterS, &attempt), Claim::kBusy);
  EXPECT_EQ(ClaimCell(store, "other_host_stale", "v", kDefaultStaleAfterS, &attempt), Claim::kClaimed);
  EXPECT_EQ(ClaimCell(store, "no_such_cell", "v", kDefaultStaleAfterS, &attempt), Claim::kMissing);
  // Only the claimant finishes a cell, and a done cell stays done.
  EXPECT_FALSE(FinishCell(store, "dead_pid", dead, "failed", "not mine"));
  EXPECT_TRUE(FinishCell(store, "dead_pid", getpid(), "done", ""));
  EXPECT_FALSE(FinishCell(store, "dead_pid", getpid(), "failed", "killed on its way out"));
  EXPECT_EQ(LoadCell(store, "dead_pid")->status, "done");
  EXPECT_EQ(ClaimCell(store, "dead_pid", "v", kDefaultStaleAfterS, &attempt), Claim::kAlreadyDone);
}

}  // namespace
}  // namespace harness

// Cluster results without a cluster: the real psl-harness worker in shard mode (`worker --shard-dir`, what a
// Slurm task runs) on a real task, and `collect` merging its shards into a main store: a done cell merges once
// and a second merge changes nothing, its curve equals the local pool's, a worker killed mid-run is merged as
// interrupted and the next attempt resumes, SIGTERM interrupts, a live holder is never run twice, a truncated
// shard is reported and never merged as done. Also the batch script's content (tests/slurm runs it for real).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "harness/api/errors.h"
#include "harness/grid/grid.h"
#include "harness/run/slurm.h"
#include "harness/store/cells.h"
#include "harness/store/merge.h"
#include "harness/store/shard.h"

namespace harness {
namespace {

namespace fs = std::filesystem;

class Shards : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           (std::string("shards_") + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(fs::path(PSL_SOURCE_DIR) / "experiments" / "budgets.yaml", dir_ / "budgets.yaml");
    results_ = (dir_ / "results").string();
    db_ = (dir_ / "main" / "psl.db").string();
  }

  // One `random` cell on RS-Lift at the smoke budget with `fixed` lines; registered in the main store and
  // written to the results directory as a launcher would.
  const Cell& MakeCell(const std::string& fixed) {
    const fs::path path = dir_ / "grid.yaml";
    std::ofstream(path) << "name: shards\nbudget: smoke\ngrid:\n  method: [random]\n  task: [RS-Lift]\n  seed: [0]\n"
                        << "fixed:\n" << fixed;
    grid_ = LoadGrid(path.string(), std::nullopt);
    Store store = Store::Open(db_);
    store.Migrate();
    RegisterGrid(store, grid_);
    WriteCellFile(results_, grid_.cells[0], grid_.name, 0);
    return grid_.cells[0];
  }

  pid_t StartWorker(const std::string& id) {
    const std::string log = (dir_ / "worker.txt").string();
    const pid_t pid = fork();
    if (pid == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      execl(PSL_HARNESS_BIN, PSL_HARNESS_BIN, "worker", "--shard-dir", results_.c_str(), "--cell", id.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  }

  static int Wait(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  std::string WorkerLog() {
    std::stringstream ss;
    ss << std::ifstream(dir_ / "worker.txt").rdbuf();
    return ss.str();
  }

  // Waits until the random method's checkpoint says at least `episodes` training episodes are done.
  bool WaitForCheckpoint(const std::string& id, int64_t episodes) {
    const fs::path file = fs::path(ShardCheckpointDir(results_, id)) / "random_progress.txt";
    for (int i = 0; i < 1200; ++i) {
      int64_t done = -1;
      if (std::ifstream in(file); in >> done && done >= episodes) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  MergeReport Merge() {
    Store store = Store::Open(db_);
    return MergeShards(store, results_, {grid_.cells[0].id}, MergeOptions{});
  }

  int64_t Count(const std::string& db, const std::string& sql) {
    Store store = Store::OpenReadOnly(db);
    Stmt q(store.db(), sql);
    return q.Step() ? q.Int(0) : -1;
  }

  CellRow Row() {
    Store store = Store::OpenReadOnly(db_);
    return *LoadCell(store, grid_.cells[0].id);
  }

  fs::path dir_;
  std::string results_, db_;
  Grid grid_;
};

// The deterministic columns of a cell's curve and episodes, one line per row.
std::string Results(const std::string& db, const std::string& id) {
  Store store = Store::OpenReadOnly(db);
  std::string out;
  Stmt c(store.db(), "SELECT episodes, env_steps, success_rate, return_mean, stages_mean, n_eval FROM curve "
                     "WHERE cell_id = ? ORDER BY episodes");
  c.Bind(1, id);
  while (c.Step()) out += fmt::format("curve {} {} {} {} {} {}\n", c.Int(0), c.Int(1), c.Double(2), c.Double(3), c.Double(4), c.Int(5));
  Stmt e(store.db(), "SELECT phase, ep_index, at_episode, success, ep_return, length FROM episodes WHERE cell_id = ? "
                     "ORDER BY phase, ep_index");
  e.Bind(1, id);
  while (e.Step()) out += fmt::format("ep {} {} {} {} {} {}\n", e.Text(0), e.Int(1), e.Int(2), e.Int(3), e.Double(4), e.Int(5));
  return out;
}

TEST_F(Shards, DoneShardMergesOnceAndEqualsTheLocalPool) {
  const Cell& cell = MakeCell("  train_episodes: 4\n");
  ASSERT_EQ(Wait(StartWorker(cell.id)), 0) << WorkerLog();
  ASSERT_EQ(ReadLive(ShardLivePath(results_, cell.id, 1))->status, "done");
  const MergeReport first = Merge();
  EXPECT_EQ(first.attempts_read, 1);
  EXPECT_EQ(first.cells_changed, 1);
  EXPECT_GT(first.rows_changed, 0);
  EXPECT_TRUE(first.problems.empty());
  const MergeReport second = Merge();
  EXPECT_EQ(second.rows_changed, 0);
  EXPECT_EQ(second.cells_changed, 0);
  EXPECT_EQ(Row().status, "done");
  EXPECT_EQ(Row().attempts, 1);
  // The same cell through the local pool.
  const std::string local = (dir_ / "local" / "psl.db").string();
  const std::string cmd = fmt::format("{} run {} --db {} > {} 2>&1", PSL_HARNESS_BIN, grid_.path, local,
                                      (dir_ / "local.txt").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(Results(db_, cell.id), Results(local, cell.id));
  EXPECT_EQ(Count(db_, "SELECT COUNT(*) FROM curve"), 3);  // points at 0, 2, 4
  // A second worker on a done cell does nothing.
  ASSERT_EQ(Wait(StartWorker(cell.id)), 0);
  EXPECT_EQ(ShardAttempts(results_, cell.id), std::vector<int64_t>{1});
}

TEST_F(Shards, KilledAttemptMergesAsInterruptedAndTheNextResumes) {
  const Cell& cell = MakeCell("  train_episodes: 6\n  random.debug_sleep_s: 0.3\n");
  const pid_t worker = StartWorker(cell.id);
  ASSERT_TRUE(WaitForCheckpoint(cell.id, 2));
  kill(worker, SIGKILL);
  Wait(worker);
  EXPECT_EQ(ReadLive(ShardLivePath(results_, cell.id, 1))->status, "running");
  const MergeReport killed = Merge();
  EXPECT_EQ(killed.killed, 1);
  EXPECT_EQ(Row().status, "interrupted");
  EXPECT_GE(Count(db_, "SELECT COUNT(*) FROM curve"), 2);
  EXPECT_LT(Count(db_, "SELECT COUNT(*) FROM curve"), 4);
  ASSERT_EQ(Wait(StartWorker(cell.id)), 0) << WorkerLog();
  Merge();
  EXPECT_EQ(Row().status, "done");
  EXPECT_EQ(Row().attempts, 2);
  EXPECT_EQ(Count(db_, "SELECT COUNT(*) FROM curve"), 4);  // 0, 2, 4, 6: nothing lost, nothing twice
  EXPECT_EQ(Count(db_, "SELECT COUNT(*) FROM episodes WHERE phase = 'train'"), 6);
  EXPECT_EQ(Count(db_, "SELECT COUNT(*) FROM metrics WHERE key = 'random.resumed_at_episode'"), 1);
}

TEST_F(Shards, SigtermInterruptsAndALiveHolderIsNotRunTwice) {
  const Cell& cell = MakeCell("  train_episodes: 40\n  random.debug_sleep_s: 0.5\n");
  const pid_t worker = StartWorker(cell.id);
  ASSERT_TRUE(WaitForCheckpoint(cell.id, 0));
  EXPECT_EQ(Wait(StartWorker(cell.id)), 4) << WorkerLog();  // kWorkerBusy
  const MergeReport live = Merge();
  EXPECT_EQ(live.running, 1);
  EXPECT_EQ(live.attempts_read, 0);  // a live shard is not opened
  EXPECT_EQ(Row().status, "running");
  kill(worker, SIGTERM);
  EXPECT_EQ(Wait(worker), 3);  // kWorkerInterrupted
  EXPECT_EQ(ReadLive(ShardLivePath(results_, cell.id, 1))->status, "interrupted");
  Merge();
  EXPECT_EQ(Row().status, "interrupted");
  EXPECT_EQ(Row().error, "stopped by a signal");
}

TEST_F(Shards, TruncatedShardIsReportedNeverDoneAndTheCellStartsOver) {
  const Cell& cell = MakeCell("  train_episodes: 4\n");
  ASSERT_EQ(Wait(StartWorker(cell.id)), 0) << WorkerLog();
  const std::string shard = ShardDbPath(results_, cell.id, 1);
  fs::resize_file(shard, fs::file_size(shard) / 2);
  const MergeReport r = Merge();
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_TRUE(r.problems[0].latest);
  EXPECT_EQ(r.problems[0].path, shard);
  EXPECT_NE(Row().status, "done");
  EXPECT_EQ(Count(db_, "SELECT COUNT(*) FROM curve"), 0);
  // The rerun cannot build on the lost rows: it starts over and records the whole cell.
  ASSERT_EQ(Wait(StartWorker(cell.id)), 0) << WorkerLog();
  EXPECT_NE(WorkerLog().find("starts over"), std::string::npos) << WorkerLog();
  const MergeReport again = Merge();
  EXPECT_FALSE(again.problems.at(0).latest);
  EXPECT_EQ(Row().status, "done");
  EXPECT_EQ(Count(db_, "SELECT COUNT(*) FROM curve"), 3);
  EXPECT_EQ(Count(db_, "SELECT COUNT(*) FROM metrics WHERE key = 'random.resumed_at_episode'"), 0);
}

TEST_F(Shards, WorkerRefusesACellFileWhoseConfigIsNotItsId) {
  const Cell& cell = MakeCell("  train_episodes: 2\n");
  const std::string file = ShardCellFile(results_, cell.id);
  std::stringstream ss;
  ss << std::ifstream(file).rdbuf();
  std::string text = ss.str();
  text.replace(text.find("\"train_episodes\": 2"), 19, "\"train_episodes\": 3");
  std::ofstream(file) << text;
  EXPECT_EQ(Wait(StartWorker(cell.id)), 2) << WorkerLog();
  EXPECT_NE(WorkerLog().find("edited by hand"), std::string::npos) << WorkerLog();
}

TEST_F(Shards, BatchScriptCarriesTheLimitsAndOneCellPerTask) {
  const Cell& cell = MakeCell("  train_episodes: 2\n");
  SlurmOptions o;
  o.results_dir = "/shared/res";
  o.worker_binary = "/opt/psl/psl-harness";
  o.partition = "gpu";
  o.account = "lab";
  o.max_parallel = 4;
  o.gpus_per_cell = 1;
  o.extra_args = {"--qos=low"};
  const std::string s = BatchScript(grid_, {&cell, &cell}, o);
  for (const char* line : {"#SBATCH --array=0-1%4\n", "#SBATCH --cpus-per-task=1\n", "#SBATCH --mem=4G\n",
                           "#SBATCH --time=10\n", "#SBATCH --requeue\n", "#SBATCH --signal=B:USR1@120\n",
                           "#SBATCH --partition=gpu\n", "#SBATCH --account=lab\n", "#SBATCH --gres=gpu:1\n",
                           "#SBATCH --qos=low\n", "#SBATCH --output=/shared/res/slurm/%A_%a.out\n",
                           "RESULTS='/shared/res'\n", "PSL_HARNESS='/opt/psl/psl-harness'\n"})
    EXPECT_NE(s.find(line), std::string::npos) << line << "\n" << s;
  EXPECT_NE(s.find("  " + cell.id + "  # 1: [0] random RS-Lift seed=0\n"), std::string::npos) << s;
  EXPECT_NE(s.find("scontrol requeue \"$SLURM_JOB_ID\""), std::string::npos) << s;
  EXPECT_EQ(ArraySpec(1, 0), "0");
  EXPECT_EQ(ArraySpec(17, 0), "0-16");
  EXPECT_EQ(TimeLimitMinutes({&cell}, 0), std::nullopt);      // no limit: the partition's applies
  EXPECT_EQ(TimeLimitMinutes({&cell}, 3600), 65);              // 3600 s + 300 s margin
  o.extra_args = {"qos=low"};
  EXPECT_THROW(BatchScript(grid_, {&cell}, o), UsageError);
}

TEST_F(Shards, SlurmOptionsNeedTheSlurmBackendAndAResultsDirectory) {
  MakeCell("  train_episodes: 2\n");
  const std::string quiet = " > /dev/null 2>&1";
  auto rc = [&](const std::string& args) {
    const int status = std::system(fmt::format("{} {}{}", PSL_HARNESS_BIN, args, quiet).c_str());
    return WEXITSTATUS(status);
  };
  EXPECT_EQ(rc(fmt::format("run {} --db {} --backend slurm", grid_.path, db_)), 2);
  EXPECT_EQ(rc(fmt::format("run {} --db {} --partition p", grid_.path, db_)), 2);
  EXPECT_EQ(rc(fmt::format("collect {} --db {}", grid_.path, db_)), 2);
  EXPECT_EQ(rc(fmt::format("run {} --db {} --backend slurm --results-dir {} --dry-run", grid_.path, db_, results_)), 0);
}

}  // namespace
}  // namespace harness

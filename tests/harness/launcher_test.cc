// The real psl-harness binary end to end on a real task (RS-Lift, the `random` method at a tiny budget):
// grid errors write nothing, crashing cells are isolated, a hanging cell times out, kill -9 of the launcher and
// its workers mid-grid loses and duplicates nothing, SIGTERM stops cleanly and resumes, a cell can be run by
// (experiment, index), and the same cell reached from two grids is one row.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "harness/store/store.h"

namespace harness {
namespace {

namespace fs = std::filesystem;

class Launcher : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           (std::string("launcher_") + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(fs::path(PSL_SOURCE_DIR) / "experiments" / "budgets.yaml", dir_ / "budgets.yaml");
    db_ = (dir_ / "db" / "psl.db").string();
  }

  // A grid of `random` on RS-Lift at the smoke budget, with extra lines appended under `grid:` / after it.
  std::string WriteGrid(const std::string& name, const std::string& axes, const std::string& tail = "") {
    const fs::path path = dir_ / (name + ".yaml");
    std::ofstream(path) << "name: " << name << "\ndescription: launcher test\nbudget: smoke\ngrid:\n"
                        << "  method: [random]\n  task: [RS-Lift]\n" << axes << tail;
    return path.string();
  }

  pid_t Start(const std::vector<std::string>& args, const std::string& log, bool own_group) {
    std::vector<std::string> argv = {PSL_HARNESS_BIN};
    argv.insert(argv.end(), args.begin(), args.end());
    const pid_t pid = fork();
    if (pid == 0) {
      if (own_group) setpgid(0, 0);
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      std::vector<char*> raw;
      for (std::string& a : argv) raw.push_back(a.data());
      raw.push_back(nullptr);
      execv(raw[0], raw.data());
      _exit(127);
    }
    return pid;
  }

  static int Wait(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  // Runs psl-harness to the end; returns its exit code, its output in `output_`.
  int Harness(const std::vector<std::string>& args) {
    const std::string log = (dir_ / "out.txt").string();
    const int rc = Wait(Start(args, log, false));
    std::stringstream ss;
    ss << std::ifstream(log).rdbuf();
    output_ = ss.str();
    return rc;
  }

  int64_t Count(const std::string& sql) {
    Store store = Store::OpenReadOnly(db_);
    Stmt q(store.db(), sql);
    return q.Step() ? q.Int(0) : -1;
  }

  // Polls the database until `sql` counts at least `n` (the database may not exist yet); false after 120 s.
  bool WaitFor(const std::string& sql, int64_t n) {
    for (int i = 0; i < 2400; ++i) {
      if (fs::exists(db_)) {
        try {
          if (Count(sql) >= n) return true;
        } catch (const std::exception&) {  // schema not created yet
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  // Every cell done exactly once: curve points and episodes as the budget prescribes, none twice.
  void ExpectCompleteAndUnique(int cells, int train_episodes, int eval_points, int eval_episodes) {
    EXPECT_EQ(Count("SELECT COUNT(*) FROM cells WHERE status = 'done'"), cells) << output_;
    EXPECT_EQ(Count("SELECT COUNT(*) FROM curve"), cells * eval_points);
    EXPECT_EQ(Count("SELECT COUNT(*) FROM (SELECT DISTINCT cell_id, episodes FROM curve)"), cells * eval_points);
    EXPECT_EQ(Count("SELECT COUNT(*) FROM episodes WHERE phase = 'train'"), cells * train_episodes);
    EXPECT_EQ(Count("SELECT COUNT(*) FROM episodes WHERE phase = 'eval'"), cells * eval_points * eval_episodes);
    EXPECT_EQ(Count("SELECT MAX(n) FROM (SELECT COUNT(*) AS n FROM curve GROUP BY cell_id)"), eval_points);
    // Each attempt records its wall and CPU seconds.
    EXPECT_EQ(Count("SELECT COUNT(DISTINCT cell_id) FROM metrics WHERE key = 'worker.attempt_cpu_s' AND value > 0"),
              cells);
  }

  fs::path dir_;
  std::string db_;
  std::string output_;
};

TEST_F(Launcher, GridErrorExitsTwoAndWritesNothing) {
  const std::string grid = WriteGrid("bad", "  seed: [0]\n  random.debug_fial: [none]\n");
  EXPECT_EQ(Harness({"run", grid, "--db", db_}), 2);
  EXPECT_NE(output_.find("random.debug_fial"), std::string::npos) << output_;
  EXPECT_FALSE(fs::exists(db_));
  const std::string good = WriteGrid("good", "  seed: [0, 1]\n");
  EXPECT_EQ(Harness({"run", good, "--db", db_, "--dry-run"}), 0);
  EXPECT_NE(output_.find("to run: 2"), std::string::npos) << output_;
  EXPECT_FALSE(fs::exists(db_)) << "--dry-run must not write";
  EXPECT_EQ(Harness({"run", good, "--db", db_, "--expect-none"}), 3);
  EXPECT_FALSE(fs::exists(db_)) << "--expect-none must not write when cells would run";
}

TEST_F(Launcher, CrashingCellsAreIsolatedAndRetried) {
  const std::string grid = WriteGrid("crash", "  seed: [0]\n  random.debug_fail: [none, abort, segfault, throw]\n");
  EXPECT_EQ(Harness({"run", grid, "--db", db_, "--jobs", "2", "--retries", "1"}), 1) << output_;
  auto status_of = [&](const std::string& how) {
    return "SELECT COUNT(*) FROM cells WHERE json_extract(config, '$.params.\"random.debug_fail\"') = '" + how + "'";
  };
  EXPECT_EQ(Count(status_of("none") + " AND status = 'done'"), 1);
  for (const char* how : {"abort", "segfault", "throw"})
    EXPECT_EQ(Count(status_of(how) + " AND status = 'failed' AND attempts = 2"), 1) << how;
  EXPECT_EQ(Count(status_of("abort") + " AND error LIKE '%signal 6%failing on purpose (abort)%'"), 1);
  EXPECT_EQ(Count(status_of("segfault") + " AND error LIKE '%signal 11%'"), 1);
  EXPECT_EQ(Count(status_of("throw") + " AND error LIKE '%debug_fail=throw%'"), 1);
  // Failed cells are not rerun unless asked; the status report names the reasons.
  EXPECT_EQ(Harness({"run", grid, "--db", db_, "--expect-none"}), 0) << output_;
  EXPECT_EQ(Harness({"run", grid, "--db", db_, "--expect-none", "--rerun-failed"}), 3) << output_;
  EXPECT_EQ(Harness({"status", grid, "--db", db_}), 0);
  EXPECT_NE(output_.find("1 done"), std::string::npos) << output_;
  EXPECT_NE(output_.find("3 failed"), std::string::npos) << output_;
  EXPECT_NE(output_.find("Segmentation fault"), std::string::npos) << output_;
}

TEST_F(Launcher, HangingCellTimesOut) {
  const std::string grid = WriteGrid("hang", "  seed: [0]\n  random.debug_fail: [hang]\n");
  // The limit covers process start-up (seconds on a loaded 2-core machine) plus the hang.
  EXPECT_EQ(Harness({"run", grid, "--db", db_, "--timeout", "8", "--grace", "1"}), 1) << output_;
  EXPECT_EQ(Count("SELECT COUNT(*) FROM cells WHERE status = 'failed' AND attempts = 1 AND "
                  "error LIKE 'timed out after 8 s%'"), 1);
}

// kill -9 of the whole process group (launcher and workers, as a machine crash would) mid-grid, then a rerun.
TEST_F(Launcher, KillNineMidGridThenRerunLosesAndDuplicatesNothing) {
  const std::string grid =
      WriteGrid("kill", "  seed: [0, 1, 2]\n", "fixed:\n  train_episodes: 4\n  random.debug_sleep_s: 0.3\n");
  const pid_t launcher = Start({"run", grid, "--db", db_, "--jobs", "2"}, (dir_ / "kill.txt").string(), true);
  // Mid-grid: at least one worker has recorded training episodes and not finished.
  ASSERT_TRUE(WaitFor("SELECT COUNT(*) FROM cells c WHERE status = 'running' AND EXISTS "
                      "(SELECT 1 FROM episodes e WHERE e.cell_id = c.id AND e.phase = 'train')",
                      1));
  kill(-launcher, SIGKILL);
  Wait(launcher);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the workers die with the group
  const int64_t left_running = Count("SELECT COUNT(*) FROM cells WHERE status = 'running'");
  EXPECT_GE(left_running, 1);
  EXPECT_LT(Count("SELECT COUNT(*) FROM cells WHERE status = 'done'"), 3);
  EXPECT_EQ(Harness({"run", grid, "--db", db_, "--jobs", "2"}), 0) << output_;
  EXPECT_NE(output_.find("stale"), std::string::npos) << output_;
  // smoke budget: eval_every 2, eval_episodes 2; 4 training episodes -> points at 0, 2, 4.
  ExpectCompleteAndUnique(3, 4, 3, 2);
  EXPECT_GE(Count("SELECT COUNT(*) FROM cells WHERE attempts = 2"), left_running);
  EXPECT_EQ(Harness({"run", grid, "--db", db_, "--expect-none"}), 0) << output_;
}

// SIGTERM to the launcher only: nothing new starts, running cells checkpoint and are marked interrupted, the
// launcher prints how to resume; the resumed cells continue from their checkpoints.
TEST_F(Launcher, SigtermStopsCleanlyAndTheNextRunResumes) {
  const std::string grid =
      WriteGrid("term", "  seed: [0, 1, 2]\n", "fixed:\n  train_episodes: 4\n  random.debug_sleep_s: 0.3\n");
  const std::string log = (dir_ / "term.txt").string();
  const pid_t launcher = Start({"run", grid, "--db", db_, "--jobs", "2"}, log, true);
  ASSERT_TRUE(WaitFor("SELECT COUNT(*) FROM episodes WHERE phase = 'train' AND ep_index >= 1", 1));
  kill(launcher, SIGTERM);
  EXPECT_EQ(Wait(launcher), 130);
  std::stringstream ss;
  ss << std::ifstream(log).rdbuf();
  EXPECT_NE(ss.str().find("resume with:"), std::string::npos) << ss.str();
  EXPECT_EQ(Count("SELECT COUNT(*) FROM cells WHERE status = 'running'"), 0);
  EXPECT_GE(Count("SELECT COUNT(*) FROM cells WHERE status = 'interrupted'"), 1);
  EXPECT_EQ(Harness({"run", grid, "--db", db_, "--jobs", "2"}), 0) << output_;
  ExpectCompleteAndUnique(3, 4, 3, 2);
  EXPECT_GE(Count("SELECT COUNT(*) FROM metrics WHERE key = 'random.resumed_at_episode'"), 1);
}

// `make smoke` deletes the database but not the checkpoints beside it; a fresh database must not resume from them.
TEST_F(Launcher, RecreatedDatabaseIgnoresOldCheckpoints) {
  const std::string grid = WriteGrid("recreate", "  seed: [0]\n");
  ASSERT_EQ(Harness({"run", grid, "--db", db_}), 0) << output_;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db_ + suffix);
  ASSERT_EQ(Harness({"run", grid, "--db", db_}), 0) << output_;
  ExpectCompleteAndUnique(1, 2, 2, 2);
}

TEST_F(Launcher, WorkerByIndexAndOneRowForACellOfTwoGrids) {
  const std::string first = WriteGrid("first", "  seed: [0, 1]\n");
  EXPECT_EQ(Harness({"run", first, "--db", db_, "--filter", "seed=0"}), 0) << output_;
  EXPECT_EQ(Count("SELECT COUNT(*) FROM cells WHERE status = 'pending'"), 1);
  // One task of a would-be Slurm array: the cell at index 1 of experiment "first".
  EXPECT_EQ(Harness({"worker", "--db", db_, "--experiment", "first", "--index", "1"}), 0) << output_;
  EXPECT_EQ(Count("SELECT COUNT(*) FROM cells WHERE status = 'done'"), 2);
  const std::string second = WriteGrid("second", "  seed: [1]\n");
  EXPECT_EQ(Harness({"run", second, "--db", db_, "--expect-none"}), 0) << output_;
  EXPECT_EQ(Count("SELECT COUNT(*) FROM cells"), 2);
  EXPECT_EQ(Count("SELECT COUNT(*) FROM experiment_cells"), 3);
  EXPECT_EQ(Harness({"export", "--db", db_, "--out", (dir_ / "csv").string()}), 0) << output_;
  std::string header;
  std::getline(std::ifstream(dir_ / "csv" / "curve.csv"), header);
  EXPECT_EQ(header, "cell_id,episodes,env_steps,wall_s,success_rate,return_mean,stages_mean,n_eval");
}

}  // namespace
}  // namespace harness

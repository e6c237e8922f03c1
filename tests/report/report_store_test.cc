#include "harness/report/stored_cells.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <unistd.h>

#include <filesystem>

#include "harness/api/errors.h"

namespace harness {
namespace {

// The public schema's tables that reports read, with two cells of one experiment and one of another.
constexpr char kFixture[] = R"(
CREATE TABLE experiment_cells(experiment TEXT, cell_id TEXT, cell_index INTEGER, PRIMARY KEY(experiment, cell_id));
CREATE TABLE cells(id TEXT PRIMARY KEY, experiment TEXT, method TEXT, task TEXT, seed INTEGER, config TEXT,
                   status TEXT, attempts INTEGER, error TEXT, host TEXT, pid INTEGER, heartbeat REAL,
                   started_at REAL, ended_at REAL, code_version TEXT);
CREATE TABLE curve(cell_id TEXT, episodes INTEGER, env_steps INTEGER, wall_s REAL, success_rate REAL,
                   return_mean REAL, stages_mean REAL, n_eval INTEGER, PRIMARY KEY(cell_id, episodes));
INSERT INTO cells(id, method, task, seed, config, status) VALUES
  ('a', 'psl', 'RS-Can', 3, '{"budget":{"name":"quick"},"params":{"seq.pose_noise_sigma":0.1}}', 'done'),
  ('b', 'psl', 'RS-Can', 4, '{"budget":{"name":"quick"},"params":{}}', 'failed'),
  ('c', 'random', 'RS-Lift', 0, '{"budget":{"name":"smoke"},"params":{}}', 'done');
INSERT INTO experiment_cells VALUES ('g', 'b', 1), ('g', 'a', 0), ('other', 'c', 0);
INSERT INTO curve VALUES ('a', 100, 0, 0, 0.8, 0, 0, 10), ('a', 0, 0, 0, 0.1, 0, 0, 10), ('c', 0, 0, 0, 1, 0, 0, 10);
CREATE TABLE episodes(cell_id TEXT, phase TEXT, ep_index INTEGER, at_episode INTEGER, success INTEGER,
                      ep_return REAL, length INTEGER, stages_completed INTEGER, PRIMARY KEY(cell_id, phase, ep_index));
INSERT INTO episodes VALUES ('a', 'eval', 0, 0, 1, 0, 50, 2), ('a', 'eval', 1, 0, 0, 0, 50, 1),
  ('a', 'eval', 2, 0, 0, 0, 50, 0), ('a', 'train', 0, 0, 0, 0, 50, 0), ('c', 'eval', 0, 0, 0, 0, 50, 0);
CREATE TABLE metrics(cell_id TEXT, key TEXT, step INTEGER, value REAL, PRIMARY KEY(cell_id, key, step));
INSERT INTO metrics VALUES ('a', 'fail.ik', 1, 1), ('a', 'fail.grasp_slipped', 2, 1), ('a', 'fail.ik', 7, 1),
  ('a', 'time.cell_s', 0, 12), ('c', 'fail.ik', 0, 1);
)";

class StoreFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / fmt::format("report_store_{}.db", getpid())).string();
    std::filesystem::remove(path_);
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, kFixture, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string path_;
};

TEST_F(StoreFixture, ReadsOneExperimentsCellsInGridOrderWithSortedCurves) {
  std::vector<StoredCell> cells = LoadStoredCells(path_, "g");
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].id, "a");
  EXPECT_EQ(cells[0].seed, 3u);
  EXPECT_EQ(cells[0].budget, "quick");
  EXPECT_DOUBLE_EQ(cells[0].config["params"]["seq.pose_noise_sigma"].get<double>(), 0.1);
  ASSERT_EQ(cells[0].curve.size(), 2u);
  EXPECT_EQ(cells[0].curve[0].episodes, 0);
  EXPECT_DOUBLE_EQ(cells[0].curve[1].success_rate, 0.8);
  EXPECT_EQ(cells[1].status, "failed");
  EXPECT_TRUE(cells[1].curve.empty());
}

TEST_F(StoreFixture, SumsFailureReasonsAndCountsEvaluationEpisodesPerCell) {
  std::vector<StoredCell> cells = LoadStoredCells(path_, "g");
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].eval_episodes, 3);  // train episodes are not counted
  ASSERT_EQ(cells[0].failures.size(), 2u);  // other metrics (time.cell_s) are not failures
  EXPECT_DOUBLE_EQ(cells[0].failures.at("ik"), 2.0);
  EXPECT_DOUBLE_EQ(cells[0].failures.at("grasp_slipped"), 1.0);
  EXPECT_EQ(cells[1].eval_episodes, 0);
  EXPECT_TRUE(cells[1].failures.empty());  // cell c's failure belongs to another experiment
}

// A cell that another grid ran (registered under 'other') is read when its id is one the grid expands to.
TEST_F(StoreFixture, ReadsTheGridsOwnIdsRegisteredUnderAnotherExperiment) {
  std::vector<StoredCell> cells = LoadStoredCells(path_, "g", {"a", "c", "not-stored"});
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0].id, "a");  // registered under g, in its grid order
  EXPECT_EQ(cells[1].id, "b");
  EXPECT_EQ(cells[2].id, "c");  // then the others
  EXPECT_EQ(cells[2].curve.size(), 1u);
  EXPECT_EQ(cells[2].eval_episodes, 1);
  EXPECT_DOUBLE_EQ(cells[2].failures.at("ik"), 1.0);
  EXPECT_EQ(LoadStoredCells(path_, "nope", {"c"}).size(), 1u);
}

TEST_F(StoreFixture, UnknownExperimentIsEmpty) { EXPECT_TRUE(LoadStoredCells(path_, "nope").empty()); }

TEST(ReportStore, MissingDatabaseIsAUsageError) {
  EXPECT_THROW(LoadStoredCells("/nonexistent/psl.db", "g"), UsageError);
}

}  // namespace
}  // namespace harness

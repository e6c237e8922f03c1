// `psl-harness export GRID` and `import DIR` end to end with the real binary: a grid of real cells (the random
// method on RS-Lift at the smoke budget, half of them failing on purpose) is run, exported and imported into a
// fresh store, and `table`, `status` (of the grid and of the whole store) and `plot` (the PNGs)
// give the same bytes on both stores, and so does a second export, from the imported store. A second import
// changes nothing; a damaged folder exits 2 naming file, line and column, and leaves the store as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/report/harness_process.h"

namespace {

namespace fs = std::filesystem;

using test_report::ReadFile;

class ResultsCli : public testing::Test {
 protected:
  void SetUp() override {
    // Per test and process: ctest runs the cases of this file as parallel processes (and other checkouts may run
    // them at the same time), which must not share a folder.
    const std::string test = testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::path(testing::TempDir()) / ("results_cli_" + test + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(fs::path(PSL_SOURCE_DIR) / "experiments" / "budgets.yaml", dir_ / "budgets.yaml");
    grid_ = (dir_ / "io.yaml").string();
    std::ofstream(grid_) << "name: io\ndescription: export/import test\nbudget: smoke\ngrid:\n"
                            "  method: [random]\n  task: [RS-Lift]\n  seed: [0, 1]\n"
                            "  random.debug_fail: [none, throw]\n";
  }

  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  // Runs psl-harness; returns its exit code, stdout in out_, stderr in err_.
  int Harness(const std::vector<std::string>& args) { return test_report::RunHarness(args, dir_, &out_, &err_); }

  // What the reports print for a store: the table (its other formats: results_csv_test.cc), status of the grid
  // and of the store.
  std::vector<std::string> Reports(const std::string& db) {
    std::vector<std::string> out;
    EXPECT_EQ(Harness({"table", grid_, "--db", db, "--max"}), 0) << err_;
    out.push_back(out_);
    EXPECT_EQ(Harness({"status", grid_, "--db", db}), 0) << err_;
    out.push_back(out_);
    EXPECT_EQ(Harness({"status", "--db", db}), 0) << err_;
    out.push_back(out_);
    return out;
  }

  fs::path dir_;
  std::string grid_, out_, err_;
};

TEST_F(ResultsCli, TableStatusAndPlotReadAnImportedStoreAsTheOriginal) {
  const std::string source = (dir_ / "source.db").string(), target = (dir_ / "target.db").string();
  const std::string folder = (dir_ / "measured" / "io").string();
  ASSERT_EQ(Harness({"run", grid_, "--db", source, "--jobs", "2"}), 1) << err_;  // two cells fail on purpose
  ASSERT_EQ(Harness({"export", grid_, "--db", source, "--out", folder}), 0) << err_;
  EXPECT_NE(out_.find("export io (budget smoke): 4 cells"), std::string::npos) << out_;
  ASSERT_EQ(Harness({"import", folder, "--db", target}), 0) << err_;
  EXPECT_NE(out_.find("4 cells, 4 new, 0 replaced"), std::string::npos) << out_;
  const std::vector<std::string> want = Reports(source), got = Reports(target);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(got[i], want[i]) << "report " << i;
  EXPECT_NE(want[0].find("failed"), std::string::npos) << want[0];

  for (const std::string& db : {source, target})
    ASSERT_EQ(Harness({"plot", grid_, "--db", db, "--reps", "100", "--out", db + ".figures"}), 0) << err_;
  int pngs = 0;
  for (const auto& f : fs::directory_iterator(source + ".figures")) {
    if (f.path().extension() != ".png") continue;  // PDFs carry their creation time
    pngs += 1;
    EXPECT_EQ(ReadFile(fs::path(target + ".figures") / f.path().filename()), ReadFile(f.path())) << f.path();
  }
  EXPECT_GT(pngs, 0);

  // Every row of every exported file: the imported store exports the same bytes.
  const std::string again = (dir_ / "measured" / "again").string();
  ASSERT_EQ(Harness({"export", grid_, "--db", target, "--out", again}), 0) << err_;
  int files = 0;
  for (const auto& f : fs::directory_iterator(folder)) {
    files += 1;
    EXPECT_EQ(ReadFile(fs::path(again) / f.path().filename()), ReadFile(f.path())) << f.path();
  }
  EXPECT_EQ(files, 7);

  const std::string once = ReadFile(target);
  ASSERT_EQ(Harness({"import", folder, "--db", target}), 0) << err_;
  EXPECT_NE(out_.find("0 new, 0 replaced (unfinished in the store), 4 unchanged"), std::string::npos) << out_;
  EXPECT_EQ(ReadFile(target), once);
}

TEST_F(ResultsCli, ADamagedFolderExitsTwoNamingFileLineAndColumnAndTouchesNoStore) {
  const std::string source = (dir_ / "source.db").string(), target = (dir_ / "target.db").string();
  const fs::path folder = dir_ / "measured";
  ASSERT_EQ(Harness({"run", grid_, "--db", source, "--jobs", "2", "--filter", "random.debug_fail=none"}), 0) << err_;
  ASSERT_EQ(Harness({"export", grid_, "--db", source, "--out", folder.string()}), 0) << err_;
  const std::string curve = ReadFile(folder / "curve.csv");

  // A missing column: the store named by --db is not even created.
  std::string edited = curve;
  edited.replace(edited.find(",n_eval\n"), 8, "\n");
  std::ofstream(folder / "curve.csv", std::ios::binary) << edited;
  EXPECT_EQ(Harness({"import", folder.string(), "--db", target}), 2);
  EXPECT_EQ(err_, std::string("psl-harness: ") + (folder / "curve.csv").string() +
                      ":1: missing column 'n_eval' (format version 1 has: cell, episodes, env_steps, wall_s, "
                      "success_rate, return_mean, stages_mean, n_eval)\n");
  EXPECT_FALSE(fs::exists(target));

  // A bad value: a store that exists keeps every byte.
  std::ofstream(folder / "curve.csv", std::ios::binary) << curve;
  ASSERT_EQ(Harness({"import", folder.string(), "--db", target}), 0) << err_;
  const std::string before = ReadFile(target);
  edited = curve;
  const size_t second_line = edited.find('\n') + 1;
  edited.replace(edited.find(',', second_line), 1, ",x");  // the episodes field of line 2 becomes "x<number>"
  std::ofstream(folder / "curve.csv", std::ios::binary) << edited;
  EXPECT_EQ(Harness({"import", folder.string(), "--db", target}), 2);
  EXPECT_NE(err_.find((folder / "curve.csv").string() + ":2: column episodes: 'x"), std::string::npos) << err_;
  EXPECT_EQ(ReadFile(target), before);
  // --table dumps whole tables and takes no grid.
  EXPECT_EQ(Harness({"export", grid_, "--db", source, "--table", "curve"}), 2);
}

}  // namespace

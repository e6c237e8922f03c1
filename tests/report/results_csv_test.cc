// The committed-results CSV (harness/store/export_csv.h, import_csv.h) in process: a store with every kind of row
// the reports read (done, failed, pending, running and interrupted cells; NULLs, NaN metrics, reals that need 17
// digits, error texts with commas, quotes and newlines) goes through export and import into a fresh store, and
// every row of every table the reports read comes back equal, and so does `table`'s output. Then idempotence,
// conflicts, replacement of unfinished cells, and bad folders, each named by file and line.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "harness/api/errors.h"
#include "harness/grid/grid.h"
#include "harness/report/format.h"
#include "harness/report/stored_cells.h"
#include "harness/report/table.h"
#include "harness/store/cells.h"
#include "harness/store/export_csv.h"
#include "harness/store/import_csv.h"
#include "harness/store/sqlite_recorder.h"

namespace harness {
namespace {

namespace fs = std::filesystem;

constexpr char kBudgets[] =
    "tiny:\n  doc: test\n  train_episodes: 6\n  eval_every: 3\n  eval_episodes: 2\n  seeds: 2\n  cell_timeout_s: 0\n";
constexpr char kGrid[] =
    "name: g\ndescription: \"round trip, with a comma and \\\"quotes\\\"\"\nbudget: tiny\n"
    "grid:\n  method: [psl, saycan, scripted]\n  task: [RS-Can]\n  seed: budget\n";
constexpr char kOtherGrid[] =
    "name: other\nbudget: tiny\ngrid:\n  method: [psl, random]\n  task: [RS-Can]\n  seed: [0]\n";

std::string ReadFile(const fs::path& path) {
  std::stringstream s;
  s << std::ifstream(path, std::ios::binary).rdbuf();
  return s.str();
}

void WriteFile(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Every row of `table` that `where` selects, each value with its SQLite storage class, reals exactly.
std::vector<std::string> Rows(Store& store, const std::string& table, const std::string& where) {
  std::vector<std::string> cols;
  {
    Stmt info(store.db(), "SELECT name FROM pragma_table_info(?1) ORDER BY cid");
    info.Bind(1, table);
    while (info.Step()) cols.push_back(info.Text(0));
  }
  std::string select, order;
  for (size_t i = 0; i < cols.size(); ++i) {
    select += fmt::format("{}typeof({}), {}", i ? ", " : "", cols[i], cols[i]);
    order += fmt::format("{}{}", i ? ", " : "", cols[i]);
  }
  Stmt q(store.db(), fmt::format("SELECT {} FROM {} WHERE {} ORDER BY {}", select, table, where, order));
  std::vector<std::string> rows;
  while (q.Step()) {
    std::string row;
    for (size_t i = 0; i < cols.size(); ++i) {
      const std::string type = q.Text(2 * i);
      const int v = static_cast<int>(2 * i + 1);
      row += fmt::format("{}={}:{}|", cols[i], type, type == "real" ? fmt::format("{}", q.Double(v)) : q.Text(v));
    }
    rows.push_back(row);
  }
  return rows;
}

// The rows `table`, `status` and `plot` read about experiment g (training-interval metrics are the import's own).
std::map<std::string, std::vector<std::string>> ReportRows(Store& store) {
  const std::string cells = "cell_id IN (SELECT cell_id FROM experiment_cells WHERE experiment = 'g')";
  return {{"experiments", Rows(store, "experiments", "name = 'g'")},
          {"experiment_cells", Rows(store, "experiment_cells", "experiment = 'g'")},
          {"cells", Rows(store, "cells", "id IN (SELECT cell_id FROM experiment_cells WHERE experiment = 'g')")},
          {"curve", Rows(store, "curve", cells)},
          {"episodes", Rows(store, "episodes", cells + " AND phase = 'eval'")},
          {"metrics", Rows(store, "metrics", cells + " AND key NOT LIKE 'train_interval.%'")}};
}

// Every row of every table: for "nothing changed".
std::vector<std::string> Dump(Store& store) {
  std::vector<std::string> all;
  for (const char* t : {"experiments", "experiment_cells", "cells", "curve", "episodes", "metrics"})
    for (const std::string& r : Rows(store, t, "1")) all.push_back(std::string(t) + ": " + r);
  return all;
}

void SetStatus(Store& store, const Cell& cell, const std::string& status, const std::string& error, int attempts) {
  Stmt q(store.db(), "UPDATE cells SET status = ?1, error = ?2, attempts = ?3, host = 'vm', pid = 4242, "
                     "heartbeat = 1797595604.455143, started_at = 1797595600.1, ended_at = ?4, "
                     "code_version = '96ac876-dirty' WHERE id = ?5");
  q.Bind(1, status);
  if (error.empty()) q.BindNull(2);
  else q.Bind(2, error);
  q.Bind(3, attempts);
  if (status == "running") q.BindNull(4);
  else q.Bind(4, 1797595607.5711591);
  q.Bind(5, cell.id).Run();
}

// A learner's rows: 6 training episodes, curve points at 0, 3, 6 with 2 evaluation episodes each, metrics.
void RecordLearner(Store& store, const Cell& cell, int points) {
  std::atomic<bool> stop{false};
  SqliteRecorder rec(&store, cell.id, "", &stop);
  for (int i = 0; i < 3 * (points - 1); ++i)
    rec.Episode({"train", i, 0, i % 2 == 1, 1.0 / (i + 3), 50 - i, i % 3});
  for (int p = 0; p < points; ++p) {
    rec.Curve({3 * p, 150 * p, 0.1 + p / 3.0, p / 2.0, 2.0 / 3 + p, 0.5 * p, 2});
    for (int e = 0; e < 2; ++e) rec.Episode({"eval", 2 * p + e, 3 * p, e == 1, std::sqrt(2.0 + p + e), 50, e});
    rec.Metric("rl.critic_loss", 150 * p, 0.1 * p + 1e-300);
    rec.Metric("eval.q_gap", 150 * p, p == 1 ? std::numeric_limits<double>::quiet_NaN() : -p / 7.0);
  }
  rec.Metric("worker.attempt_wall_s", 1, 12.25);
}

class ResultsCsv : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("results_csv_" + std::string(testing::UnitTest::GetInstance()
                                                                            ->current_test_info()
                                                                            ->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const BudgetPresets budgets = ParseBudgets(kBudgets, "budgets.yaml");
    grid_ = LoadGridText(kGrid, "g.yaml", budgets, RegistrySchema());
    other_ = LoadGridText(kOtherGrid, "other.yaml", budgets, RegistrySchema());
    ASSERT_EQ(grid_.cells.size(), 6u);  // psl, saycan, scripted x seeds 0, 1
  }

  Store Fresh(const std::string& name) {
    Store s = Store::Open((dir_ / name).string());
    s.Migrate();
    return s;
  }

  const Cell& CellOf(const std::string& method, uint64_t seed) const {
    for (const Cell& c : grid_.cells)
      if (c.method == method && c.seed == seed) return c;
    throw std::logic_error("no such cell");
  }

  // The source store: every status, failures, NULLs, NaN, a cell shared with another grid.
  Store Source() {
    Store s = Fresh("source.db");
    RegisterGrid(s, grid_);
    RegisterGrid(s, other_);
    RecordLearner(s, CellOf("psl", 0), 3);
    SetStatus(s, CellOf("psl", 0), "done", "", 1);
    RecordLearner(s, CellOf("psl", 1), 2);
    SetStatus(s, CellOf("psl", 1), "failed", "worker exited with status 1\nlast, stderr \"line\"\n", 3);
    {
      std::atomic<bool> stop{false};
      SqliteRecorder rec(&s, CellOf("saycan", 0).id, "", &stop);
      rec.Curve({0, 0, 3.5, 0.5, 1.25, 1.5, 2});
      rec.Episode({"eval", 0, 0, true, 2.5, 80, 2});
      rec.Episode({"eval", 1, 0, false, 0.5, 100, 1});
      rec.Metric("fail.grasp_slipped", 1, 1.0);
    }
    SetStatus(s, CellOf("saycan", 0), "done", "", 1);
    RecordLearner(s, CellOf("scripted", 0), 1);
    SetStatus(s, CellOf("scripted", 0), "running", "", 1);
    RecordLearner(s, CellOf("scripted", 1), 2);
    SetStatus(s, CellOf("scripted", 1), "interrupted", "", 2);
    return s;  // saycan seed 1 stays pending with no results
  }

  // As `psl-harness table` reads a store: the grid's cells by id, wherever they were registered.
  std::string Table(const std::string& db, TableFormat format) {
    std::vector<std::string> ids;
    for (const Cell& c : grid_.cells) ids.push_back(c.id);
    return RenderTable(BuildTable(grid_, LoadStoredCells(db, "g", ids), {}), format, {.show_max = true});
  }

  fs::path dir_;
  Grid grid_, other_;
};

TEST_F(ResultsCsv, RoundTripKeepsEveryRowTheReportsReadAndTheTable) {
  Store source = Source();
  const ExportSummary summary = ExportGridResults(source, grid_, (dir_ / "out").string());
  EXPECT_EQ(summary.cells, 6);
  EXPECT_EQ(summary.running, 1);
  Store target = Fresh("target.db");
  const ImportSummary imported = ImportResults(target, ReadResultsFolder((dir_ / "out").string()));
  EXPECT_EQ(imported.added, 6);
  EXPECT_TRUE(imported.experiment_added);
  const auto want = ReportRows(source), got = ReportRows(target);
  for (const auto& [table, rows] : want) {
    EXPECT_FALSE(rows.empty()) << table;
    EXPECT_EQ(got.at(table), rows) << table;
  }
  for (TableFormat f : {TableFormat::kMarkdown, TableFormat::kCsv, TableFormat::kLatex})
    EXPECT_EQ(Table((dir_ / "target.db").string(), f), Table((dir_ / "source.db").string(), f));
  // Only g's cells and memberships travel: the cell of `other` alone and the membership in `other` stay behind.
  EXPECT_EQ(Rows(target, "cells", "method = 'random'").size(), 0u);
  EXPECT_EQ(Rows(target, "experiment_cells", "experiment = 'other'").size(), 0u);
}

// figC2 reads cells that learn_rs ran: a cell another grid registered is exported with this grid (at its position
// here), so the folder's table is the store's.
TEST_F(ResultsCsv, ACellAnotherGridRanTravelsWithThisGrid) {
  Store source = Fresh("source.db");
  RegisterGrid(source, other_);  // g itself was never run (no experiments row): its psl seed 0 cell is other's
  RecordLearner(source, CellOf("psl", 0), 3);
  SetStatus(source, CellOf("psl", 0), "done", "", 1);
  const ExportSummary summary = ExportGridResults(source, grid_, (dir_ / "out").string());
  EXPECT_EQ(summary.cells, 1);
  EXPECT_EQ(summary.not_stored, 5);
  Store target = Fresh("target.db");
  ImportResults(target, ReadResultsFolder((dir_ / "out").string()));
  EXPECT_EQ(Rows(target, "experiment_cells", "experiment = 'g'").size(), 1u);
  EXPECT_EQ(Rows(target, "experiments", "name = 'g'").size(), 1u);
  EXPECT_EQ(Table((dir_ / "target.db").string(), TableFormat::kCsv), Table((dir_ / "source.db").string(), TableFormat::kCsv));
}

TEST_F(ResultsCsv, TrainingEpisodesAreSummedPerEvaluationIntervalAndSurviveAReExport) {
  Store source = Source();
  ExportGridResults(source, grid_, (dir_ / "first").string());
  const std::string train = ReadFile(dir_ / "first" / "train_intervals.csv");
  // psl seed 0 is cell 0 (grid order): episodes 0..2 and 3..5, returns 1/(i+3), successes at odd i.
  EXPECT_NE(train.find(fmt::format("0,0,3,3,1,{},147,3\n", 1.0 / 3 + 1.0 / 4 + 1.0 / 5)), std::string::npos) << train;
  EXPECT_NE(train.find(fmt::format("0,3,6,3,2,{},138,3\n", 1.0 / 6 + 1.0 / 7 + 1.0 / 8)), std::string::npos) << train;
  Store target = Fresh("target.db");
  ImportResults(target, ReadResultsFolder((dir_ / "first").string()));
  EXPECT_EQ(Rows(target, "episodes", "phase = 'train'").size(), 0u);
  EXPECT_GT(Rows(target, "metrics", "key = 'train_interval.successes'").size(), 0u);
  ExportGridResults(target, grid_, (dir_ / "second").string());
  for (const auto& entry : fs::directory_iterator(dir_ / "first"))
    EXPECT_EQ(ReadFile(dir_ / "second" / entry.path().filename()), ReadFile(entry.path())) << entry.path();
}

TEST_F(ResultsCsv, ExportIsDeterministicAndNaNMetricsStayNull) {
  Store source = Source();
  ExportGridResults(source, grid_, (dir_ / "a").string());
  ExportGridResults(source, grid_, (dir_ / "b").string());
  for (const auto& entry : fs::directory_iterator(dir_ / "a"))
    EXPECT_EQ(ReadFile(dir_ / "b" / entry.path().filename()), ReadFile(entry.path()));
  const std::string metrics = ReadFile(dir_ / "a" / "metrics.csv");
  EXPECT_NE(metrics.find(",nan,"), std::string::npos) << metrics;
  Store target = Fresh("target.db");
  ImportResults(target, ReadResultsFolder((dir_ / "a").string()));
  EXPECT_EQ(Rows(target, "metrics", "key = 'eval.q_gap' AND value IS NULL").size(), 3u);  // psl 0, 1, scripted 1
}

TEST_F(ResultsCsv, ImportingTwiceChangesNothing) {
  Store source = Source();
  ExportGridResults(source, grid_, (dir_ / "out").string());
  Store target = Fresh("target.db");
  const ResultsFolder folder = ReadResultsFolder((dir_ / "out").string());
  ImportResults(target, folder);
  const std::vector<std::string> once = Dump(target);
  const ImportSummary again = ImportResults(target, folder);
  EXPECT_EQ(again.unchanged, 6);
  EXPECT_EQ(again.added + again.replaced, 0);
  EXPECT_FALSE(again.experiment_added);
  EXPECT_EQ(Dump(target), once);
  // Into the store it came from: every cell is already there, exactly so.
  const std::vector<std::string> before = Dump(source);
  EXPECT_EQ(ImportResults(source, folder).unchanged, 6);
  EXPECT_EQ(Dump(source), before);
}

TEST_F(ResultsCsv, ADoneCellWithOtherResultsIsAConflictAndNothingIsWritten) {
  Store source = Source();
  ExportGridResults(source, grid_, (dir_ / "out").string());
  const ResultsFolder folder = ReadResultsFolder((dir_ / "out").string());
  Store target = Fresh("target.db");
  ImportResults(target, folder);
  target.Exec(fmt::format("UPDATE curve SET success_rate = 0.75 WHERE cell_id = '{}' AND episodes = 3",
                          CellOf("psl", 0).id));
  target.Exec(fmt::format("DELETE FROM experiment_cells WHERE cell_id = '{}'", CellOf("saycan", 0).id));
  const std::vector<std::string> before = Dump(target);
  try {
    ImportResults(target, folder);
    FAIL() << "expected a conflict";
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("1 of the 6 cells"), std::string::npos) << what;
    EXPECT_NE(what.find("psl RS-Can seed=0 (" + CellOf("psl", 0).id.substr(0, 10) + ")"), std::string::npos) << what;
    EXPECT_NE(what.find("curve row 2 (episodes 3): success_rate 0.75 vs 0.5"), std::string::npos) << what;
  }
  EXPECT_EQ(Dump(target), before);  // the membership the import would have added is rolled back too
}

TEST_F(ResultsCsv, AnUnfinishedCellIsReplacedByADoneOneButNotByAnotherUnfinishedOne) {
  Store source = Source();
  ExportGridResults(source, grid_, (dir_ / "out").string());
  const ResultsFolder folder = ReadResultsFolder((dir_ / "out").string());
  Store target = Fresh("target.db");
  RegisterGrid(target, grid_);  // every cell pending with no results: each is replaced
  EXPECT_EQ(ImportResults(target, folder).replaced, 5);  // saycan seed 1 is pending in both, the same row
  EXPECT_EQ(ReportRows(target).at("curve"), ReportRows(source).at("curve"));

  Store other = Fresh("other.db");
  RegisterGrid(other, grid_);
  RecordLearner(other, CellOf("psl", 0), 1);
  SetStatus(other, CellOf("psl", 0), "failed", "killed", 1);   // the folder has it done: replaced
  RecordLearner(other, CellOf("psl", 1), 1);
  SetStatus(other, CellOf("psl", 1), "interrupted", "", 1);    // the folder has it failed: a conflict
  try {
    ImportResults(other, folder);
    FAIL() << "expected a conflict";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("the store has it interrupted, the folder failed"), std::string::npos)
        << e.what();
  }
}

// A folder exported from the source store, then damaged by `edit`; ReadResultsFolder must name file and line.
class BadFolder : public ResultsCsv {
 protected:
  std::string Error(const std::string& file, const std::function<std::string(std::string)>& edit) {
    Store source = Source();
    const fs::path out = dir_ / "bad";
    ExportGridResults(source, grid_, out.string());
    WriteFile(out / file, edit(ReadFile(out / file)));
    try {
      ReadResultsFolder(out.string());
    } catch (const UsageError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string Out(const std::string& file) { return (dir_ / "bad" / file).string(); }
};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST_F(BadFolder, MissingColumn) {
  const std::string e = Error("curve.csv", [](std::string t) { return Replace(t, ",n_eval\n", "\n"); });
  EXPECT_NE(e.find(Out("curve.csv") + ":1: missing column 'n_eval'"), std::string::npos) << e;
}

TEST_F(BadFolder, TruncatedInsideARow) {
  const std::string e = Error("eval_episodes.csv", [](std::string t) { return t.substr(0, t.size() - 4); });
  EXPECT_NE(e.find(Out("eval_episodes.csv") + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST_F(BadFolder, TruncatedAtALineEnd) {
  const std::string e = Error("curve.csv", [](std::string t) { return t.substr(0, t.rfind('\n', t.size() - 2) + 1); });
 EXPECT_NE(e.find(Out("curve.csv") + ": 8 rows, but " + Out("manifest.csv") + ":"), std::string::npos) << e;
}

TEST_F(BadFolder, QuoteNeverClosed) {
  const std::string e = Error("cells.csv", [](std::string t) { return t.substr(0, t.size() - 10) + "\n"; });
  EXPECT_NE(e.find("a quoted field is never closed"), std::string::npos) << e;
}

TEST_F(BadFolder, UnknownFormatVersion) {
  EXPECT_EQ(Error("manifest.csv", [](std::string t) { return Replace(t, "format_version,1", "format_version,9"); }),
            Out("manifest.csv") + ":2: format_version 9 is not one this psl-harness reads (it reads 1; a newer "
                                  "psl-harness wrote this folder?)");
}

TEST_F(BadFolder, AConfigThatIsNotTheIdsIsAnError) {
  // An edited config: the id no longer names it.
  const std::string e = Error("cells.csv", [](std::string t) {
    return Replace(t, "\"\"seq.stage_timeout\"\":25", "\"\"seq.stage_timeout\"\":26");
  });
  EXPECT_NE(e.find(Out("cells.csv") + ":2: column id: " + CellOf("psl", 0).id +
                   " is not the sha256 of the row's config"),
            std::string::npos)
      << e;
}

TEST_F(ResultsCsv, CellsOfABuildWithOtherParametersAreImportedAndReportedAsStale) {
  Store source = Source();
  ExportGridResults(source, grid_, (dir_ / "out").string());
  // This build as if psl had gained a parameter since the folder was written.
  GridSchema newer = RegistrySchema();
  for (methods::MethodInfo& m : newer.methods)
    if (m.name == "psl") m.params.push_back(IntParam("psl.added_since", 1, 0, 9, "a parameter added later"));
  const ResultsFolder folder = ReadResultsFolder((dir_ / "out").string(), newer);
  ASSERT_EQ(folder.stale.size(), 2u);  // psl seeds 0 and 1
  EXPECT_NE(folder.stale[0].find("cells.csv:2: cell " + CellOf("psl", 0).id.substr(0, 10) +
                                 " (code version 96ac876-dirty): "),
            std::string::npos) << folder.stale[0];
  EXPECT_NE(folder.stale[0].find("psl.added_since"), std::string::npos) << folder.stale[0];
  Store target = Fresh("target.db");
  EXPECT_EQ(ImportResults(target, folder).added, 6);
}

TEST_F(BadFolder, ValueOfTheWrongTypeAndAReferenceToNoCell) {
  EXPECT_NE(Error("curve.csv", [](std::string t) { return Replace(t, "\n0,3,", "\n0,three,"); })
                .find(Out("curve.csv") + ":3: column episodes: 'three' is not an integer"),
            std::string::npos);
  EXPECT_NE(Error("eval_episodes.csv", [](std::string t) { return Replace(t, "\n0,", "\n17,"); })
                .find(Out("eval_episodes.csv") + ":2: column cell: 17 is no row of cells.csv (it has 6 rows)"),
            std::string::npos);
}

TEST_F(BadFolder, MetricsHeader) {
  EXPECT_NE(Error("metrics.csv", [](std::string t) { return Replace(t, "cell,step,", "cell,stop,"); })
                .find(Out("metrics.csv") + ":1: the header must begin with 'cell,step'"),
            std::string::npos);
}

}  // namespace
}  // namespace harness

#include "harness/report/table.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "harness/report/format.h"

namespace harness {
namespace {

methods::Budget QuickBudget() {
  methods::Budget b;
  b.name = "quick";
  b.train_episodes = 100;
  b.eval_every = 50;
  b.eval_episodes = 10;
  return b;
}

Cell MakeCell(const std::string& method, const std::string& task, uint64_t seed, double sigma) {
  Cell c;
  c.method = method;
  c.task = task;
  c.seed = seed;
  c.params = ParamSet({{"seq.pose_noise_sigma", sigma}});
  c.budget = QuickBudget();
  c.id = fmt::format("{}-{}-{}-{}", method, task, seed, sigma);
  return c;
}

Grid NamedGrid(const std::string& name) {
  Grid grid;
  grid.name = name;
  grid.budget_name = "quick";
  return grid;
}

StoredCell Stored(const Cell& c, std::vector<StoredPoint> curve, const std::string& status = "done") {
  StoredCell s;
  s.id = c.id;
  s.method = c.method;
  s.task = c.task;
  s.seed = c.seed;
  s.status = status;
  s.budget = "quick";
  s.curve = std::move(curve);
  return s;
}

PaperNumber Paper(const std::string& label, const std::string& method, const std::string& task, double mean,
                  std::map<std::string, std::string> setting = {}) {
  PaperNumber p;
  p.label = label;
  p.method = method;
  p.task = task;
  p.mean = mean;
  p.spread = 0.1;
  p.setting = std::move(setting);
  return p;
}

TEST(Summarize, SampleStandardDeviation) {
  SeedSummary s = Summarize({0.0, 1.0});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean, 0.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(0.5));  // sum of squares 0.5 over n - 1 = 1
  EXPECT_DOUBLE_EQ(Summarize({0.4}).std, 0.0);
}

TEST(NormalizeValue, NumbersCompareByValue) {
  EXPECT_EQ(NormalizeText("0.10"), NormalizeValue(ParamValue(0.1)));
  EXPECT_EQ(NormalizeText("0"), NormalizeValue(ParamValue(int64_t{0})));
  EXPECT_EQ(NormalizeText("wrist"), "wrist");
  EXPECT_EQ(NormalizeValue(ParamValue(true)), "true");
}

// Two tasks, a method the paper has and one it does not, a paper-only method and a paper-only task.
TEST(BuildTable, TasksAsColumnsKeepPaperRowsAndColumnsThatDoNotRun) {
  Grid grid;
  grid.name = "t";
  grid.budget_name = "quick";
  for (const char* task : {"RS-Can", "RS-Lift"})
    for (uint64_t seed : {0, 1}) grid.cells.push_back(MakeCell("psl", task, seed, 0));
  // A shared key with another value in another method only (two defaults) is no ablation axis.
  grid.cells.push_back(MakeCell("random", "RS-Can", 0, 0.3));
  std::vector<StoredCell> stored = {
      Stored(grid.cells[0], {{0, 0.3}, {50, 0.9}, {100, 0.6}, {150, 0.9}}),  // final (0.9+0.6+0.9)/3, max 0.9
      Stored(grid.cells[1], {{0, 0.0}, {50, 0.5}, {100, 1.0}}),              // final 0.5, max 1.0
      Stored(grid.cells[2], {}, "failed"),
  };
  PaperTable paper;
  paper.title = "Table X";
  paper.numbers = {Paper("PSL", "psl", "RS-Can", 1.0), Paper("E2E", "e2e", "RS-Can", 0.3),
                   Paper("PSL", "psl", "RS-Bread", 1.0)};
  ResultTable t = BuildTable(grid, stored, {paper});
  EXPECT_EQ(t.column_key, "task");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"RS-Can", "RS-Bread", "RS-Lift"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].label, "PSL");
  EXPECT_EQ(t.rows[1].label, "E2E");
  EXPECT_EQ(t.rows[2].label, "random");

  const TableEntry& can = t.entries[0][0];
  EXPECT_EQ(can.expected, 2);
  EXPECT_EQ(can.finished, 2);
  EXPECT_DOUBLE_EQ(can.final_success.mean, 0.65);
  EXPECT_DOUBLE_EQ(can.max_success.mean, 0.95);
  EXPECT_DOUBLE_EQ(can.paper->mean, 1.0);
  EXPECT_EQ(OursText(can, false), "0.65 ± 0.21 (n=2)");
  EXPECT_EQ(OursText(t.entries[0][1], false), "not run");       // RS-Bread: paper only
  EXPECT_EQ(PaperText(t.entries[0][1]), "1.00 ± 0.10");
  EXPECT_EQ(OursText(t.entries[0][2], false), "failed (1/2)");  // RS-Lift: one failed, one not stored
  EXPECT_EQ(PaperText(t.entries[0][2]), "—");
  EXPECT_EQ(OursText(t.entries[1][0], false), "not run");       // E2E: paper only
  EXPECT_EQ(OursText(t.entries[2][0], false), "pending (0/1)");
}

// The headline is the mean of the last three points, not the last one alone; short curves use what they have.
TEST(FinalSuccess, IsTheMeanOfTheLastThreeEvaluationPoints) {
  EXPECT_DOUBLE_EQ(FinalSuccess({{0, 0.0}, {1, 1.0}, {2, 1.0}, {3, 0.1}, {4, 0.7}}), 0.6);
  EXPECT_DOUBLE_EQ(FinalSuccess({{0, 0.4}, {1, 0.8}}), 0.6);
  EXPECT_DOUBLE_EQ(FinalSuccess({{0, 0.9}}), 0.9);  // a planner's one evaluation
  EXPECT_DOUBLE_EQ(FinalSuccess({}), 0.0);
}

// learn_rs zips the exploration schedule with the task: a value that follows the task is no ablation axis, so
// each method keeps one row.
TEST(BuildTable, ASettingThatChangesOnlyWithTheTaskSplitsNoRow) {
  Grid grid;
  grid.name = "per_task";
  grid.budget_name = "quick";
  for (uint64_t seed : {0, 1}) {
    grid.cells.push_back(MakeCell("psl", "RS-Lift", seed, 0.01));
    grid.cells.push_back(MakeCell("psl", "RS-Can", seed, 0.02));
  }
  std::vector<StoredCell> stored;
  for (const Cell& c : grid.cells) stored.push_back(Stored(c, {{100, c.task == "RS-Lift" ? 1.0 : 0.5}}));
  ResultTable t = BuildTable(grid, stored, {});
  EXPECT_EQ(t.column_key, "task");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].label, "psl");
  EXPECT_EQ(OursText(t.entries[0][0], false), "1.00 ± 0.00 (n=2)");  // columns in first-seen order: RS-Lift
  EXPECT_EQ(OursText(t.entries[0][1], false), "0.50 ± 0.00 (n=2)");
  // The same key swept within a task is an axis again: one row per value (0.01, 0.02, 0.5).
  grid.cells.push_back(MakeCell("psl", "RS-Can", 0, 0.5));
  EXPECT_EQ(BuildTable(grid, stored, {}).rows.size(), 3u);
}

// tableC2 sweeps psl's place pre-pose on one task. The sweep splits psl's rows only (saycan declares the key
// too), and the paper's PSL row, which names no pre-pose, stands beside the cells at the declared default.
TEST(BuildTable, ASweepOfOneMethodSplitsOnlyItsRowsAndThePaperRowStandsAtTheDefault) {
  Grid grid = NamedGrid("c2");
  auto add = [&](const std::string& method, const std::string& task, const std::string& place) {
    Cell c = MakeCell(method, task, 0, 0);
    c.params = ParamSet({{"seq.place", place}});
    c.id = fmt::format("{}-{}-{}", method, task, place);
    grid.cells.push_back(c);
  };
  for (const char* task : {"MW-BinPick", "MW-Assembly"}) {
    add("psl", task, "fixed");
    add("saycan", task, "fixed");
  }
  add("psl", "MW-Assembly", "held");
  grid.method_defaults["psl"] = ParamSet({{"seq.place", std::string("fixed")}});
  grid.method_defaults["saycan"] = grid.method_defaults["psl"];
  std::vector<StoredCell> stored;
  for (const Cell& c : grid.cells) stored.push_back(Stored(c, {{100, c.id == "psl-MW-Assembly-held" ? 1.0 : 0.3}}));
  PaperTable paper;
  paper.numbers = {Paper("PSL", "psl", "MW-Assembly", 1.0), Paper("SayCan", "saycan", "MW-Assembly", 0.5)};
  ResultTable t = BuildTable(grid, stored, {paper});
  EXPECT_EQ(t.column_key, "task");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"MW-Assembly", "MW-BinPick"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].label, "PSL");
  EXPECT_EQ(t.rows[1].label, "SayCan");
  EXPECT_EQ(t.rows[2].label, "psl seq.place=held");
  EXPECT_EQ(OursText(t.entries[0][0], false), "0.30 ± 0.00 (n=1)");  // the fixed pre-pose, beside the paper's 1.0
  EXPECT_DOUBLE_EQ(t.entries[0][0].paper->mean, 1.0);
  EXPECT_EQ(OursText(t.entries[0][1], false), "0.30 ± 0.00 (n=1)");
  EXPECT_EQ(OursText(t.entries[1][1], false), "0.30 ± 0.00 (n=1)");  // saycan keeps one row
  EXPECT_DOUBLE_EQ(t.entries[1][0].paper->mean, 0.5);
  EXPECT_EQ(OursText(t.entries[2][0], false), "1.00 ± 0.00 (n=1)");
  EXPECT_FALSE(t.entries[2][0].paper.has_value());
  EXPECT_EQ(OursText(t.entries[2][1], false), "not run");
}

// Table 3's layout: one task, a swept parameter the paper also sweeps: its values become the columns.
TEST(BuildTable, OneTaskSweepPutsTheParameterInTheColumns) {
  Grid grid;
  grid.name = "noise";
  grid.budget_name = "quick";
  for (double sigma : {0.5, 0.0, 0.1}) grid.cells.push_back(MakeCell("psl", "RS-Can", 0, sigma));
  std::vector<StoredCell> stored = {Stored(grid.cells[2], {{100, 0.7}})};
  PaperTable paper;
  paper.numbers = {Paper("SayCan", "saycan", "RS-Can", 0.93, {{"seq.pose_noise_sigma", "0.01"}}),
                   Paper("PSL", "psl", "RS-Can", 0.75, {{"seq.pose_noise_sigma", "0.10"}})};
  ResultTable t = BuildTable(grid, stored, {paper});
  EXPECT_EQ(t.column_key, "seq.pose_noise_sigma");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"0", "0.01", "0.1", "0.5"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].label, "SayCan");
  EXPECT_EQ(t.rows[1].label, "PSL");
  const TableEntry& psl_01 = t.entries[1][2];
  EXPECT_EQ(psl_01.finished, 1);
  EXPECT_DOUBLE_EQ(psl_01.final_success.mean, 0.7);
  EXPECT_DOUBLE_EQ(psl_01.paper->mean, 0.75);
  EXPECT_EQ(OursText(t.entries[0][1], false), "not run");
  EXPECT_DOUBLE_EQ(t.entries[0][1].paper->mean, 0.93);
  EXPECT_EQ(OursText(t.entries[1][0], false), "pending (0/1)");
}

TEST(BuildTable, CellsWithoutTheColumnKeyAreNamedInANote) {
  Grid grid;
  grid.name = "noise";
  grid.budget_name = "quick";
  for (double sigma : {0.0, 0.1}) grid.cells.push_back(MakeCell("psl", "RS-Can", 0, sigma));
  Cell oracle = MakeCell("scripted", "RS-Can", 0, 0);
  oracle.params = ParamSet();
  grid.cells.push_back(oracle);
  ResultTable t = BuildTable(grid, {}, {});
  EXPECT_EQ(t.column_key, "seq.pose_noise_sigma");
  ASSERT_EQ(t.notes.size(), 1u);
  EXPECT_EQ(t.notes[0], "1 cells of 'scripted' are not shown: the method does not declare seq.pose_noise_sigma");
}

TEST(BuildTable, ADoneCellWithoutEvaluationPointsIsNotPending) {
  Grid grid;
  grid.name = "g";
  grid.budget_name = "quick";
  grid.cells.push_back(MakeCell("psl", "RS-Can", 0, 0));
  ResultTable t = BuildTable(grid, {Stored(grid.cells[0], {}, "done")}, {});
  EXPECT_EQ(OursText(t.entries[0][0], false), "done, no evaluation point (1/1)");
}

TEST(BuildTable, ARunningCellsLatestPointIsNotItsFinalOne) {
  Grid grid;
  grid.name = "g";
  grid.budget_name = "quick";
  for (uint64_t seed : {0, 1, 2}) grid.cells.push_back(MakeCell("psl", "RS-Lift", seed, 0));
  ResultTable t = BuildTable(grid,
                             {Stored(grid.cells[0], {{0, 0.0}, {3600, 1.0}, {3800, 1.0}, {4000, 1.0}}),
                              Stored(grid.cells[1], {{0, 0.0}, {3800, 0.1}}, "running"),
                              Stored(grid.cells[2], {{0, 0.0}, {200, 0.9}}, "interrupted")},
                             {});
  EXPECT_EQ(t.entries[0][0].finished, 1);
  EXPECT_EQ(OursText(t.entries[0][0], false), "1.00 ± 0.00 (n=1/3)");
}

TEST(BuildTable, CellsOfAnotherBudgetAreNamedInANote) {
  Grid grid;
  grid.name = "g";
  grid.budget_name = "quick";
  grid.cells.push_back(MakeCell("psl", "RS-Can", 0, 0));
  StoredCell old = Stored(grid.cells[0], {{10, 1.0}});
  old.id = "other";
  old.budget = "smoke";
  ResultTable t = BuildTable(grid, {old}, {});
  ASSERT_EQ(t.notes.size(), 1u);
  EXPECT_NE(t.notes[0].find("budget 'smoke'"), std::string::npos);
  EXPECT_NE(t.notes[0].find("--budget smoke"), std::string::npos);
}

TEST(RenderTable, MarkdownCsvAndLatexShowOursBesidePaper) {
  Grid grid;
  grid.name = "g";
  grid.budget_name = "quick";
  grid.cells.push_back(MakeCell("psl", "RS-Can", 0, 0));
  PaperTable paper;
  paper.numbers = {Paper("PSL", "psl", "RS-Can", 1.0), Paper("TAMP", "tamp", "RS-Can", 0.9)};
  ResultTable t = BuildTable(grid, {Stored(grid.cells[0], {{0, 0.5}, {100, 0.5}})}, {paper});
  std::string md = RenderTable(t, TableFormat::kMarkdown, {});
  EXPECT_NE(md.find("| method | RS-Can ours | RS-Can paper |"), std::string::npos) << md;
  EXPECT_NE(md.find("| PSL | 0.50 ± 0.00 (n=1) | 1.00 ± 0.10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| TAMP | not run | 0.90 ± 0.10 |"), std::string::npos) << md;
  std::string with_max = RenderTable(t, TableFormat::kMarkdown, {.show_max = true});
  EXPECT_NE(with_max.find("RS-Can ours max"), std::string::npos);
  std::string csv = RenderTable(t, TableFormat::kCsv, {});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "row,method,setting,column_key,column,ours_final_mean,ours_final_std,ours_max_mean,ours_max_std,ours_n,"
            "cells_expected,cells_failed,ours_text,paper_mean,paper_spread,paper_spread_kind,budget,eval_episodes,failures,"
            "vs_paper");
  EXPECT_NE(csv.find("PSL,psl,,task,RS-Can,0.5000,0.0000,0.5000,0.0000,1,1,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",below\n"), std::string::npos) << csv;  // 0.50 against 1.00 ± 0.10
  EXPECT_NE(md.find("### Beside the paper"), std::string::npos) << md;
  EXPECT_NE(md.find("| PSL |  |  | RS-Can |"), std::string::npos) << md;
  std::string tex = RenderTable(t, TableFormat::kLatex, {});
  EXPECT_NE(tex.find("PSL & $0.50 \\pm 0.00$ (n=1) & $1.00 \\pm 0.10$ \\\\"), std::string::npos) << tex;
}

// "within" is the paper's printed ± around its mean, plus half a hundredth for its rounding.
TEST(VersusPaper, WithinTheSpreadAboveOrBelow) {
  TableEntry e;
  e.expected = e.finished = 3;
  EXPECT_EQ(VersusPaper(e), "");  // no paper number
  PaperNumber p = Paper("PSL", "psl", "RS-Can", 0.85, {});
  p.spread = 0.21;
  e.paper = p;
  e.final_success.mean = 0.64;
  EXPECT_EQ(VersusPaper(e), "within");
  e.final_success.mean = 0.60;
  EXPECT_EQ(VersusPaper(e), "below");
  e.final_success.mean = 1.0;
  EXPECT_EQ(VersusPaper(e), "within");
  e.paper->spread = 0.0;
  e.paper->mean = 0.5;
  EXPECT_EQ(VersusPaper(e), "above");
  e.final_success.mean = 0.504;  // 0.50 as printed
  EXPECT_EQ(VersusPaper(e), "within");
  e.paper->spread.reset();       // no printed spread: only the rounding
  e.final_success.mean = 0.49;
  EXPECT_EQ(VersusPaper(e), "below");
  e.finished = 0;
  EXPECT_EQ(VersusPaper(e), "");  // nothing of ours yet
}

// table2 trains e2e on fewer episodes than psl: the legend then names no one schedule for all.
TEST(RenderTable, TheLegendNamesOneScheduleOnlyWhenEveryCellRanIt) {
  Grid grid = NamedGrid("g");
  grid.cells.push_back(MakeCell("psl", "RS-Can", 0, 0));
  grid.cells.push_back(MakeCell("e2e", "RS-Can", 0, 0));
  std::string one = RenderTable(BuildTable(grid, {}, {}), TableFormat::kMarkdown, {});
  EXPECT_NE(one.find("budget `quick`: 100 training episodes, an evaluation of 10 episodes every 50"), std::string::npos)
      << one;
  grid.cells[1].budget.train_episodes = 50;
  std::string mixed = RenderTable(BuildTable(grid, {}, {}), TableFormat::kMarkdown, {});
  EXPECT_EQ(mixed.find("100 training episodes, an evaluation"), std::string::npos) << mixed;
  EXPECT_NE(mixed.find("budget `quick`, whose training episodes and evaluations differ between methods"),
            std::string::npos)
      << mixed;
}

TEST(RenderTable, FailureReasonsArePooledOverSeedsAsSharesOfEvaluationEpisodes) {
  Grid grid;
  grid.name = "g";
  grid.budget_name = "quick";
  grid.cells.push_back(MakeCell("saycan", "RS-Can", 0, 0));
  grid.cells.push_back(MakeCell("saycan", "RS-Can", 1, 0));
  grid.cells.push_back(MakeCell("psl", "RS-Can", 0, 0));
  StoredCell a = Stored(grid.cells[0], {{0, 0.7}}), b = Stored(grid.cells[1], {{0, 0.9}});
  a.eval_episodes = b.eval_episodes = 10;
  a.failures = {{"ik", 1}, {"grasp_slipped", 2}};
  b.failures = {{"grasp_slipped", 1}};
  StoredCell c = Stored(grid.cells[2], {{0, 1.0}});
  c.eval_episodes = 10;
  ResultTable t = BuildTable(grid, {a, b, c}, {});
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(FailureText(t.entries[0][0]), "grasp_slipped 0.15, ik 0.05 (of 20)");
  EXPECT_EQ(FailureText(t.entries[1][0]), "none");
  EXPECT_EQ(FailureCounts(t.entries[0][0]), "grasp_slipped=3;ik=1");
  std::string md = RenderTable(t, TableFormat::kMarkdown, {});
  EXPECT_NE(md.find("### Why evaluation episodes failed"), std::string::npos) << md;
  EXPECT_NE(md.find("| saycan | grasp_slipped 0.15, ik 0.05 (of 20) |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| psl | none |"), std::string::npos) << md;  // rows without failures stay out of it
  std::string csv = RenderTable(t, TableFormat::kCsv, {});
  EXPECT_NE(csv.find(",20,grasp_slipped=3;ik=1,\n"), std::string::npos) << csv;  // no paper number: no vs_paper
}

TEST(RenderTable, NoFailureSectionWhenNoMethodRecordsFailures) {
  Grid grid;
  grid.name = "g";
  grid.budget_name = "quick";
  grid.cells.push_back(MakeCell("psl", "RS-Can", 0, 0));
  ResultTable t = BuildTable(grid, {Stored(grid.cells[0], {{0, 0.5}})}, {});
  EXPECT_EQ(RenderTable(t, TableFormat::kMarkdown, {}).find("Why evaluation"), std::string::npos);
  EXPECT_EQ(FailureText(t.entries[0][0]), "—");  // no evaluation episodes stored: nothing to say
}

}  // namespace
}  // namespace harness

#include "harness/report/paper.h"

#include <gtest/gtest.h>

#include "harness/api/errors.h"

namespace harness {
namespace {

constexpr char kCsv[] = R"(# Table 9 of a paper: a caption.
# grids: alpha, beta
paper_label,method,task,setting,mean,spread,spread_kind
PSL,psl,RS-Can,seq.pose_noise_sigma=0.1,0.75,0.07,± as printed, read as std
PSL (timeout),psl,RS-Can,psl.stage_termination=timeout;seq.pose_noise_sigma=0,0.69,,none reported
)";

TEST(PaperTable, ParsesRowsSettingsAndGrids) {
  PaperTable t = ParsePaperTable(kCsv, "t9.csv");
  EXPECT_EQ(t.title, "Table 9 of a paper: a caption.");
  EXPECT_EQ(t.grids, (std::vector<std::string>{"alpha", "beta"}));
  ASSERT_EQ(t.numbers.size(), 2u);
  EXPECT_EQ(t.numbers[0].setting.at("seq.pose_noise_sigma"), "0.1");
  EXPECT_DOUBLE_EQ(*t.numbers[0].spread, 0.07);
  EXPECT_EQ(t.numbers[0].spread_kind, "± as printed, read as std");  // the last column keeps its commas
  EXPECT_FALSE(t.numbers[1].spread.has_value());
  EXPECT_EQ(t.numbers[1].setting.size(), 2u);
}

TEST(PaperTable, BadNumberNamesFileLineAndColumn) {
  std::string bad = "paper_label,method,task,setting,mean,spread,spread_kind\nPSL,psl,RS-Can,,high,0,x\n";
  EXPECT_THROW(
      {
        try {
          ParsePaperTable(bad, "bad.csv");
        } catch (const UsageError& e) {
          EXPECT_STREQ(e.what(), "bad.csv:2: mean: 'high' is not a number");
          throw;
        }
      },
      UsageError);
}

TEST(PaperTable, MissingHeaderIsAnError) {
  EXPECT_THROW(ParsePaperTable("# only a comment\n", "x.csv"), UsageError);
  EXPECT_THROW(ParsePaperTable("method,task\n", "x.csv"), UsageError);
}

TEST(PaperTable, EveryShippedPaperFileParsesAndNamesItsGrid) {
  std::vector<PaperTable> t1 = PaperTablesForGrid(DefaultPaperDir(), "table1");
  ASSERT_EQ(t1.size(), 1u);
  EXPECT_EQ(t1[0].numbers.size(), 30u);  // 5 methods x 6 tasks
  EXPECT_EQ(PaperTablesForGrid(DefaultPaperDir(), "table2")[0].numbers.size(), 35u);  // 5 x 7
  EXPECT_EQ(PaperTablesForGrid(DefaultPaperDir(), "noise_ablation")[0].numbers.size(), 10u);
  EXPECT_EQ(PaperTablesForGrid(DefaultPaperDir(), "camera_ablation")[0].numbers.size(), 12u);
  EXPECT_EQ(PaperTablesForGrid(DefaultPaperDir(), "timeout_ablation")[0].numbers.size(), 2u);
  EXPECT_NO_THROW(LoadPaperTable(DefaultPaperDir() + "/tableC2.csv"));
  EXPECT_TRUE(PaperTablesForGrid(DefaultPaperDir(), "no_such_grid").empty());
}

}  // namespace
}  // namespace harness

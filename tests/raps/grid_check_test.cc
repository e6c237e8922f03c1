// Bad input: a raps cell whose primitive list or argument counts do not fit its task's library, or whose task's
// suite has no library, fails when the grid loads, naming the file, the line and the key; the CLI exits 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <unistd.h>

#include "harness/api/errors.h"
#include "harness/grid/grid.h"
#include "methods/raps/raps_env.h"

namespace methods::raps {
namespace {

const char* kBudgets = "smoke: {train_episodes: 2, eval_every: 2, eval_episodes: 2, seeds: 1, cell_timeout_s: 300}\n";

std::string LoadError(const std::string& yaml) {
  try {
    harness::LoadGridText(yaml, "exp/raps.yaml", harness::ParseBudgets(kBudgets, "budgets.yaml"),
                          harness::RegistrySchema());
  } catch (const harness::UsageError& e) {
    return e.what();
  }
  return "";
}

const char* kHead = "name: raps_bad\nbudget: smoke\n";  // lines 1-2

TEST(RapsGridCheck, TheDefaultAndAFittingListLoad) {
  EXPECT_EQ(LoadError(std::string(kHead) + "grid:\n  method: [raps]\n  task: [RS-Lift, RS-Can]\n"), "");
  EXPECT_EQ(LoadError(std::string(kHead) + "fixed: {method: raps, task: RS-Lift, raps.primitives: 'lift:1,top_grasp'}\n"),
            "");
}

TEST(RapsGridCheck, AnUnknownPrimitiveNamesTheKeyAndLine) {
  const std::string msg = LoadError(std::string(kHead) +
                                    "fixed: {method: raps, task: RS-Lift}\n"
                                    "grid:\n"
                                    "  raps.primitives: [all, 'lift,top_x_y_grasp']\n");
  EXPECT_TRUE(std::regex_search(
      msg, std::regex(R"(^exp/raps\.yaml:5: grid\.raps\.primitives: raps on task RS-Lift: unknown robosuite primitive 'top_x_y_grasp'; valid: all, or a list of move_delta_ee_pose, top_grasp)")))
      << msg;
}

TEST(RapsGridCheck, AWrongArgumentCountNamesTheKey) {
  const std::string msg = LoadError(std::string(kHead) +
                                    "methods:\n"
                                    "  raps: {raps.primitives: 'move_delta_ee_pose:2'}\n"
                                    "fixed: {method: raps, task: RS-Can}\n");
  EXPECT_TRUE(std::regex_search(
      msg, std::regex(R"(^exp/raps\.yaml:4: methods\.raps\.raps\.primitives: raps on task RS-Can: robosuite primitive 'move_delta_ee_pose' takes 3 argument\(s\), not '2')")))
      << msg;
}

TEST(RapsGridCheck, MetaWorldCellsAreCheckedAgainstTheMetaWorldLibrary) {
  EXPECT_EQ(LoadError(std::string(kHead) + "fixed: {method: raps, task: MW-BinPick, raps.primitives: 'top_x_y_grasp:3,lift'}\n"),
            "");
  const std::string robosuite_name = LoadError(std::string(kHead) +
                                               "fixed: {method: raps, task: MW-BinPick}\n"
                                               "grid:\n"
                                               "  raps.primitives: ['top_grasp,lift']\n");
  EXPECT_TRUE(std::regex_search(
      robosuite_name, std::regex(R"(^exp/raps\.yaml:5: grid\.raps\.primitives: raps on task MW-BinPick: unknown metaworld primitive 'top_grasp'; valid: all, or a list of move_delta_ee_pose, top_x_y_grasp)")))
      << robosuite_name;
  const std::string count = LoadError(std::string(kHead) + "fixed: {method: raps, task: MW-Assembly, raps.primitives: 'top_x_y_grasp:1'}\n");
  EXPECT_TRUE(std::regex_search(
      count, std::regex(R"(^exp/raps\.yaml:3: fixed\.raps\.primitives: raps on task MW-Assembly: metaworld primitive 'top_x_y_grasp' takes 3 argument\(s\), not '1')")))
      << count;
}

TEST(RapsGridCheck, ABadListFailsUnlessItsCellsAreExcluded) {
  const std::string grid = std::string(kHead) +
                           "grid:\n  method: [raps, random]\n  task: [RS-Lift, MW-BinPick]\n"
                           "methods:\n  raps: {raps.primitives: 'top_grasp'}\n";
  EXPECT_NE(LoadError(grid).find("raps on task MW-BinPick: unknown metaworld primitive 'top_grasp'"), std::string::npos)
      << LoadError(grid);
  EXPECT_EQ(LoadError(grid + "exclude:\n  - {method: raps, task: MW-BinPick}\n"), "");
}

// No registered task lacks a library now (kitchen has no tasks yet): the check itself, on a kitchen suite.
TEST(RapsGridCheck, ASuiteWithoutALibraryNamesTheTaskKey) {
  const Selection s = SelectPrimitives("K-MS-3", "kitchen", "all");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.key, "task");
  EXPECT_NE(s.error.find("K-MS-3 is a kitchen task and raps has no kitchen primitive library; libraries: robosuite, metaworld"),
            std::string::npos)
      << s.error;
}

TEST(RapsGridCheck, TheCliExitsTwoAndRunsNothing) {
  namespace fs = std::filesystem;
  // One folder per process: two test runs at once (two build folders) must not share it.
  const fs::path dir = fs::temp_directory_path() / ("psl_raps_grid_check_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "budgets.yaml") << kBudgets;
  std::ofstream(dir / "bad.yaml") << kHead << "fixed: {method: raps, task: RS-Lift, raps.primitives: 'lift:3'}\n";
  const std::string cmd = std::string(PSL_HARNESS_BIN) + " run " + (dir / "bad.yaml").string() + " --db " +
                          (dir / "x.db").string() + " > " + (dir / "out.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream out(dir / "out.txt");
  const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("fixed.raps.primitives: raps on task RS-Lift: robosuite primitive 'lift' takes 1 argument(s), not '3'"),
            std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir / "x.db")) << "nothing is written on bad input";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace methods::raps

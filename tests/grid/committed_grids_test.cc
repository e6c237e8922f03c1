// Cell ids are how users find their results in a store: a refactor must not change the id of any cell of a
// committed grid. tests/grid/golden/cell_ids.txt records, per grid file and budget, the ids in expansion order.
// A change that is meant to change ids (a new parameter, a new default) regenerates the file with
//   PSL_UPDATE_CELL_IDS=1 build/tests/grid/test_grid --gtest_filter='CommittedGrids.*'
// and says why in its commit message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "harness/grid/grid.h"

namespace harness {
namespace {

namespace fs = std::filesystem;

const fs::path kRepo = PSL_SOURCE_DIR;
const fs::path kGolden = kRepo / "tests/grid/golden/cell_ids.txt";

// "experiments/table2.yaml quick" -> ids in expansion order.
using IdsByGrid = std::map<std::string, std::vector<std::string>>;

std::vector<fs::path> CommittedGrids() {
  std::vector<fs::path> grids;
  for (const auto& entry : fs::directory_iterator(kRepo / "experiments"))
    if (entry.path().extension() == ".yaml" && entry.path().filename() != "budgets.yaml") grids.push_back(entry.path());
  std::sort(grids.begin(), grids.end());
  return grids;
}

// Every committed grid at its own budget and at `smoke` (what CI runs).
IdsByGrid ExpandAll() {
  IdsByGrid out;
  for (const fs::path& path : CommittedGrids()) {
    const std::string name = "experiments/" + path.filename().string();
    // The grid as `run GRID` expands it: with its own budget keys (`fixed: train_episodes`, per-method budget
    // overrides), which an explicit --budget, as for smoke, replaces.
    const Grid own = LoadGrid(path.string());
    for (const Cell& c : own.cells) out[name + " " + own.budget_name].push_back(c.id);
    if (own.budget_name == "smoke") continue;
    for (const Cell& c : LoadGrid(path.string(), "smoke").cells) out[name + " smoke"].push_back(c.id);
  }
  return out;
}

IdsByGrid ReadGolden() {
  IdsByGrid out;
  std::ifstream f(kGolden);
  std::string grid, budget, id;
  int index = 0;
  for (std::string line; std::getline(f, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    in >> grid >> budget >> index >> id;
    out[grid + " " + budget].push_back(id);
  }
  return out;
}

void WriteGolden(const IdsByGrid& ids) {
  fs::create_directories(kGolden.parent_path());
  std::ofstream f(kGolden);
  f << "# grid budget index cell_id (tests/grid/committed_grids_test.cc)\n";
  for (const auto& [key, list] : ids)
    for (size_t i = 0; i < list.size(); ++i) f << key << " " << i << " " << list[i] << "\n";
  ASSERT_TRUE(f.good()) << "cannot write " << kGolden;
}

TEST(CommittedGrids, CellIdsMatchTheRecordedOnes) {
  const IdsByGrid now = ExpandAll();
  if (std::getenv("PSL_UPDATE_CELL_IDS") != nullptr) {
    WriteGolden(now);
    GTEST_SKIP() << "rewrote " << kGolden;
  }
  const IdsByGrid recorded = ReadGolden();
  ASSERT_FALSE(recorded.empty()) << kGolden << " is missing or empty";
  for (const auto& [key, ids] : now) {
    auto it = recorded.find(key);
    ASSERT_NE(it, recorded.end()) << key << ": no recorded cell ids (a new grid? record them, see the file comment)";
    EXPECT_EQ(ids, it->second) << key << ": cell ids changed";
  }
  for (const auto& [key, ids] : recorded)
    EXPECT_TRUE(now.count(key)) << key << ": recorded, but the grid file or budget is gone";
}

}  // namespace
}  // namespace harness

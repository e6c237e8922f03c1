// The paper's reported numbers (results/paper/*.csv), read for the "paper" column of `psl-harness table` and
// the paper markers of the plots. File format: see results/paper/README.md. Owner: results.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace harness {

// One number the paper prints.
struct PaperNumber {
  std::string label;                          // row name as printed ("PSL", "PSL-Wrist")
  std::string method;                         // harness method that reproduces it ("psl")
  std::string task;                           // paper task name ("RS-Can", "K-MS-3")
  std::map<std::string, std::string> setting; // harness key -> value as written ("seq.pose_noise_sigma" -> "0.1")
  double mean = 0;                            // printed mean success rate, [0, 1]
  std::optional<double> spread;               // printed spread; empty when the paper prints none
  std::string spread_kind;                    // what the spread is, as far as the paper says
};

// One file: its numbers and the grids it belongs to (`# grids: a, b`).
struct PaperTable {
  std::string path;
  std::string title;                 // first comment line ("Table 1 of ...")
  std::vector<std::string> grids;
  std::vector<PaperNumber> numbers;  // in file order (the paper's row order)
};

// Parses one paper CSV. Throws UsageError "PATH:LINE: what is wrong" for a malformed file.
PaperTable ParsePaperTable(const std::string& text, const std::string& path);
PaperTable LoadPaperTable(const std::string& path);

// Every *.csv in `dir` whose `# grids:` line names `grid_name`, sorted by file name; empty if `dir` is missing.
std::vector<PaperTable> PaperTablesForGrid(const std::string& dir, const std::string& grid_name);

// The methods some *.csv in `dir` gives numbers for (psl, e2e, raps, saycan, tamp): the paper's methods.
std::set<std::string> PaperMethods(const std::string& dir);

// The directory of the paper CSVs in this source tree.
std::string DefaultPaperDir();

}  // namespace harness

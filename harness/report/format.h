// Renders a ResultTable as Markdown (the paper's layout, for results/*.md), LaTeX (the same layout) or CSV
// (one line per table entry, for scripts). Owner: results.
#pragma once

#include <string>

#include "harness/report/table.h"

namespace harness {

enum class TableFormat { kMarkdown, kCsv, kLatex };
// "md" | "csv" | "latex"; throws UsageError otherwise.
TableFormat ParseTableFormat(const std::string& name);

struct TableOptions {
  bool show_max = false;  // add a column per task with the maximum over evaluation points (the official code's log)
};

// What an entry of ours reads as: "0.85 ± 0.21 (n=3)", "not run", "pending (0/3)", "failed (3/3)".
std::string OursText(const TableEntry& entry, bool max_over_evals);
// The paper's printed number ("0.85 ± 0.21", "0.69"), or "—" when the paper prints none here.
std::string PaperText(const TableEntry& entry);
// Why evaluation episodes failed: "grasp_slipped 0.10, ik 0.03 (of 150)" (share of the entry's evaluation
// episodes, most frequent first), "none" when finished cells recorded no failure, "—" without results.
std::string FailureText(const TableEntry& entry);
// The raw counts for CSV: "grasp_slipped=15;ik=5" (sorted by reason).
std::string FailureCounts(const TableEntry& entry);
// Our mean against the paper's: "within" when it lies within the printed ± (read as the std over the paper's
// seeds; a printed number is rounded, so half a hundredth more), else "above" or "below"; "" when either side has
// no number. The README's "within / above / below" statements come from this.
std::string VersusPaper(const TableEntry& entry);

// A column's title: the task, or "key=value" for an ablation column.
std::string ColumnTitle(const ResultTable& table, const std::string& column);

std::string RenderTable(const ResultTable& table, TableFormat format, const TableOptions& options);

}  // namespace harness

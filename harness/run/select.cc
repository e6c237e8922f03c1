// Which cells of a grid run now (the resume rule): new, pending and interrupted cells always; cells left
// `running` by a dead process (see HolderAlive) always; failed cells with --rerun-failed; done cells with --force.
// A cell held by a live process never runs twice.
#include <optional>

#include "harness/run/scheduler.h"
#include "harness/store/cells.h"

namespace harness {
namespace {

// "" when the cell should not run, else the reason it runs; counts the skipped ones in `selection`.
std::string Decide(const std::optional<CellRow>& row, const SchedulerOptions& o, double now, Selection* selection) {
  if (!row) return "new";
  if (row->status == "running") {
    if (HolderAlive(*row, now, o.stale_after_s)) {
      selection->running_elsewhere += 1;
      return "";
    }
    return o.force ? "forced" : "stale";
  }
  if (o.force) return "forced";
  if (row->status == "done") {
    selection->done += 1;
    return "";
  }
  if (row->status == "failed") {
    if (o.rerun_failed) return "failed";
    selection->failed += 1;
    return "";
  }
  if (row->status == "pending" && row->attempts == 0) return "new";  // registered, never started
  return row->status;  // pending | interrupted
}

}  // namespace

Selection SelectCells(Store* store, const std::vector<const Cell*>& cells, const SchedulerOptions& options) {
  Selection selection;
  const double now = NowSeconds();
  for (const Cell* cell : cells) {
    std::optional<CellRow> row = store ? LoadCell(*store, cell->id) : std::nullopt;
    std::string reason = Decide(row, options, now, &selection);
    if (!reason.empty()) selection.to_run.push_back({cell, reason});
  }
  return selection;
}

}  // namespace harness

// `run --backend slurm` on top of the store: which cells go into the array (the local pool's resume rule, less
// the cells whose task of an earlier submission is still queued), submitting it and recording the job, and the
// merge of shards with the queue's view of which attempts still run.
#include <fmt/format.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>

#include "harness/run/scheduler.h"
#include "harness/run/slurm.h"
#include "harness/store/cells.h"
#include "harness/store/merge.h"
#include "harness/store/shard.h"

namespace harness {
namespace {

// States in which squeue still lists a task that will run or runs now.
bool InQueue(const SlurmTaskState& s) {
  return s.state != "COMPLETED" && s.state != "FAILED" && s.state != "CANCELLED" && s.state != "TIMEOUT" &&
         s.state != "OUT_OF_MEMORY" && s.state != "NODE_FAIL" && s.state != "BOOT_FAIL" && s.state != "DEADLINE" &&
         s.state != "PREEMPTED";
}

bool Runs(const SlurmTaskState& s) {
  return s.state == "RUNNING" || s.state == "COMPLETING" || s.state == "CONFIGURING" || s.state == "SIGNALING" ||
         s.state == "STAGE_OUT";
}

std::string UtcStamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm = {};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

void RecordJob(Store& store, const std::string& job, const Grid& grid, const SlurmPlan& plan, const SlurmOptions& o,
               const std::string& script_path) {
  WriteTxn txn(store);
  Stmt q(store.db(), "INSERT OR REPLACE INTO slurm_jobs(job_id, experiment, results_dir, n_tasks, script_path, "
                     "submitted_at) VALUES (?, ?, ?, ?, ?, ?)");
  q.Bind(1, job).Bind(2, grid.name).Bind(3, o.results_dir).Bind(4, static_cast<int64_t>(plan.cells.size()));
  q.Bind(5, script_path).Bind(6, NowSeconds()).Run();
  Stmt t(store.db(), "INSERT OR REPLACE INTO slurm_tasks(job_id, task_id, cell_id) VALUES (?, ?, ?)");
  for (size_t i = 0; i < plan.cells.size(); ++i) t.Bind(1, job).Bind(2, static_cast<int64_t>(i)).Bind(3, plan.cells[i]->id).Run();
  txn.Commit();
}

}  // namespace

SubmittedTasks LoadSubmittedTasks(Store& store, const std::string& experiment, bool ask_queue) {
  SubmittedTasks out;
  Stmt jobs(store.db(), "SELECT job_id FROM slurm_jobs WHERE experiment = ? ORDER BY submitted_at");
  jobs.Bind(1, experiment);
  while (jobs.Step()) out.array_jobs.push_back(jobs.Text(0));
  Stmt tasks(store.db(),
             "SELECT t.job_id, t.task_id, t.cell_id, j.results_dir FROM slurm_tasks t JOIN slurm_jobs j "
             "ON j.job_id = t.job_id WHERE j.experiment = ? ORDER BY j.submitted_at, t.task_id");
  tasks.Bind(1, experiment);
  while (tasks.Step()) out.tasks.push_back({tasks.Text(0), tasks.Int(1), tasks.Text(2), tasks.Text(3), std::nullopt});
  if (!ask_queue || out.array_jobs.empty()) {
    out.queue_known = ask_queue;
    return out;
  }
  const std::optional<std::vector<SlurmTaskState>> states = QueueStates(out.array_jobs, &out.queue_error);
  if (!states) return out;
  out.queue_known = true;
  std::map<std::pair<std::string, int64_t>, SlurmTaskState> by_task;
  for (const SlurmTaskState& s : *states) by_task[{s.array_job, s.task_id}] = s;
  for (SubmittedTask& t : out.tasks)
    if (auto it = by_task.find({t.array_job, t.task_id}); it != by_task.end()) t.queue = it->second;
  return out;
}

std::vector<std::string> ResultsDirsOf(Store& store, const std::string& experiment, const std::string& extra) {
  std::vector<std::string> dirs;
  Stmt q(store.db(), "SELECT results_dir FROM slurm_jobs WHERE experiment = ? GROUP BY results_dir "
                     "ORDER BY MIN(submitted_at)");
  q.Bind(1, experiment);
  while (q.Step()) dirs.push_back(q.Text(0));
  if (!extra.empty() && std::find(dirs.begin(), dirs.end(), extra) == dirs.end()) dirs.push_back(extra);
  return dirs;
}

MergeReport CollectShards(Store& store, const std::vector<std::string>& dirs, const std::vector<std::string>& cell_ids,
                          const SubmittedTasks& submitted, double stale_after_s) {
  MergeOptions o;
  o.stale_after_s = stale_after_s;
  if (submitted.queue_known) {
    auto running = std::make_shared<std::set<std::string>>();
    for (const SubmittedTask& t : submitted.tasks)
      if (t.queue && Runs(*t.queue)) running->insert(t.queue->job_id);
    o.slurm_job_running = [running](const std::string& job) { return running->count(job) > 0; };
  }
  MergeReport total;
  for (const std::string& dir : dirs) {
    const MergeReport r = MergeShards(store, dir, cell_ids, o);
    total.cells_with_shards += r.cells_with_shards;
    total.attempts_read += r.attempts_read;
    total.rows_changed += r.rows_changed;
    total.cells_changed += r.cells_changed;
    total.running += r.running;
    total.killed += r.killed;
    total.problems.insert(total.problems.end(), r.problems.begin(), r.problems.end());
  }
  return total;
}

SlurmPlan PlanSlurm(const Selection& selection, const SubmittedTasks& submitted) {
  std::set<std::string> queued;
  for (const SubmittedTask& t : submitted.tasks)
    if (t.queue && InQueue(*t.queue)) queued.insert(t.cell_id);
  SlurmPlan plan;
  for (const Selected& s : selection.to_run) {
    if (queued.count(s.cell->id)) {
      plan.queued += 1;
      continue;
    }
    plan.cells.push_back(s.cell);
    plan.reasons.push_back(s.reason);
  }
  return plan;
}

std::string SubmitSlurm(Store& store, const Grid& grid, const SlurmPlan& plan, const SlurmOptions& o,
                        std::string* script_path) {
  namespace fs = std::filesystem;
  for (size_t i = 0; i < plan.cells.size(); ++i) {
    const Cell& c = *plan.cells[i];
    if (plan.reasons[i] == "forced") {
      ResetCellResults(store, c.id);
      RemoveShards(o.results_dir, c.id);
    }
    WriteCellFile(o.results_dir, c, grid.name, LoadCell(store, c.id)->attempts);
  }
  fs::create_directories(fs::path(o.results_dir) / "slurm");
  const fs::path base = fs::path(o.results_dir) / "slurm" / fmt::format("{}-{}", grid.name, UtcStamp());
  *script_path = base.string() + ".sbatch";
  for (int n = 2; fs::exists(*script_path); ++n) *script_path = fmt::format("{}-{}.sbatch", base.string(), n);
  {
    std::ofstream out(*script_path);
    out << BatchScript(grid, plan.cells, o);
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", *script_path));
  }
  const std::string job = SubmitBatch(*script_path);
  RecordJob(store, job, grid, plan, o, *script_path);
  return job;
}

}  // namespace harness

#!/usr/bin/env bash
# `make test-slurm`: the Slurm back end on a real one-node cluster (start_cluster.sh), stopped again at the end.
#   smoke     the smoke grid through `run --backend slurm`, `collect` (twice: the second changes nothing), and a
#             local-pool run of the same grid: same cell ids, same curves for random and scripted, every cell
#             once; a second `run --backend slurm` submits nothing. Prints the submission overhead.
#   scancel   scancel of a running array task, then a resubmit: the cell resumes, nothing lost or doubled.
#   requeue   scontrol requeue of a running learner cell: the task resumes from its checkpoint (the new attempt
#             records no episode before it), and its curve equals an uninterrupted local run bit for bit.
#   usr1      the time-limit signal (USR1 to the batch shell): the task checkpoints and requeues itself.
#   drain     the node drained mid-grid: running tasks finish, pending ones wait, resume runs them.
#   truncate  a shard truncated by hand before collect: reported, exit 1, the cell is not done; the next run
#             starts it over.
# Usage: tests/slurm/run_tests.sh [TEST...]   (default: all; BIN= the psl-harness binary, default build/psl-harness)
set -uo pipefail
cd "$(dirname "$0")/../.."

BIN=$(realpath "${BIN:-build/psl-harness}")
WORK=$(realpath -m "${PSL_SLURM_TEST_DIR:-build/slurm-test}")
export PSL_SLURM_DIR=${PSL_SLURM_DIR:-/tmp/psl-slurm}
TESTS=("$@")
[ ${#TESTS[@]} -eq 0 ] && TESTS=(smoke scancel requeue usr1 drain truncate)
PASSED=0
FAILED=0
FAILURES=()

log() { echo "slurm-test: $*" >&2; }

cleanup() { tests/slurm/stop_cluster.sh "$PSL_SLURM_DIR"; }

# ---- helpers ----

ok() { # NAME CONDITION...
  local name=$1; shift
  if "$@"; then PASSED=$((PASSED + 1)); log "ok    $name"
  else FAILED=$((FAILED + 1)); FAILURES+=("$CURRENT: $name"); log "FAIL  $name"; fi
}
eq() { [ "$1" = "$2" ] || { log "  expected '$2', got '$1'"; return 1; }; }
q() { sqlite3 "$1" "$2"; }                  # DB SQL
wait_for() { # SECONDS COMMAND...: polls every 0.5 s
  local deadline=$(( $(date +%s) + $1 )); shift
  until "$@"; do [ "$(date +%s)" -ge "$deadline" ] && return 1; sleep 0.5; done
}
queued_tasks() { squeue --me --noheader --array --format=%F | grep -c "^$1\$"; }   # JOB
job_gone() { [ "$(queued_tasks "$1")" = 0 ]; }
running_task() { squeue --me --noheader --array --states=RUNNING --format=%i -j "$1" | head -1; }  # JOB -> JOB_TASK
has_running() { [ -n "$(running_task "$1")" ]; }
# Runs `psl-harness run GRID --backend slurm` into DIR (DIR/psl.db, DIR/results); prints the job id ("" if none).
submit() { # GRID DIR [ARGS...]
  local grid=$1 dir=$2; shift 2
  "$BIN" run "$grid" --backend slurm --results-dir "$dir/results" --db "$dir/psl.db" "$@" 2>>"$dir/run.log"
}
collect() { "$BIN" collect "$1" --db "$2/psl.db" >>"$2/collect.log" 2>&1; }   # GRID DIR
shard_of() { echo "$2/results/shards/$1"; }   # CELL DIR
# A grid of `random` (or METHOD) on RS-Lift at the smoke budget with the given lines after `grid:`.
write_grid() { # PATH NAME AXES FIXED
  mkdir -p "$(dirname "$1")"
  cp experiments/budgets.yaml "$(dirname "$1")/budgets.yaml"
  printf 'name: %s\nbudget: smoke\ngrid:\n%b\nfixed:\n%b\n' "$2" "$3" "$4" > "$1"
}
cell_ids() { q "$1" "SELECT cell_id FROM experiment_cells WHERE experiment = '$2' ORDER BY cell_index"; }
curve_of() { q "$1" "SELECT episodes, env_steps, success_rate, return_mean, stages_mean, n_eval FROM curve WHERE cell_id = '$2' ORDER BY episodes"; }

# ---- tests ----

test_smoke() {
  local dir=$WORK/smoke grid=experiments/smoke.yaml job t0 t_first t_end t_local
  t0=$(date +%s.%N)
  job=$(submit $grid "$dir" --budget smoke)
  ok "smoke: sbatch printed a job id" test -n "$job"
  wait_for 900 job_gone "$job"
  t_end=$(date +%s.%N)
  scontrol --oneliner show job "$job" > "$dir/tasks.txt"
  ok "smoke: collect exits 0" collect $grid "$dir"
  ok "smoke: a second collect changes nothing" collect $grid "$dir"
  ok "smoke: ... (its report)" grep -q "0 row(s) and 0 cell(s) changed" <(tail -1 "$dir/collect.log")
  local n; n=$(q "$dir/psl.db" "SELECT COUNT(*) FROM experiment_cells WHERE experiment = 'smoke'")   # the grid's cells
  ok "smoke: the grid has cells" test "$n" -gt 0
  ok "smoke: every cell done" eq "$(q "$dir/psl.db" "SELECT COUNT(*) FROM cells WHERE status = 'done'")" "$n"
  ok "smoke: every cell ran once (one attempt, one task)" eq \
    "$(q "$dir/psl.db" "SELECT COUNT(*) FROM cells WHERE attempts = 1") $(q "$dir/psl.db" "SELECT COUNT(*) FROM slurm_tasks")" "$n $n"
  ok "smoke: one shard per cell" eq "$(ls "$dir"/results/shards/*/attempt-*.db | wc -l)" "$n"
  t_first=$(cat "$dir"/results/shards/*/attempt-0001.live | python3 -c \
    'import json,sys; print(min(json.loads(l)["started_at"] for l in sys.stdin))')
  local t1; t1=$(date +%s.%N)
  "$BIN" run $grid --budget smoke --db "$dir/local.db" --jobs 2 > "$dir/local.log" 2>&1
  t_local=$(python3 -c "import time; print(time.time() - $t1)")
  ok "smoke: same cell ids as the local pool" eq "$(cell_ids "$dir/psl.db" smoke)" "$(cell_ids "$dir/local.db" smoke)"
  ok "smoke: local pool all done" eq "$(q "$dir/local.db" "SELECT COUNT(*) FROM cells WHERE status = 'done'")" "$n"
  local same=1 id
  for id in $(q "$dir/psl.db" "SELECT id FROM cells WHERE method IN ('random', 'scripted')"); do
    [ "$(curve_of "$dir/psl.db" "$id")" = "$(curve_of "$dir/local.db" "$id")" ] || { same=0; log "  curve differs: $id"; }
    [ -n "$(curve_of "$dir/psl.db" "$id")" ] || same=0
  done
  ok "smoke: random and scripted curves equal the local pool's" eq $same 1
  ok "smoke: a second run submits nothing" eq "$(submit $grid "$dir" --budget smoke)" ""
  "$BIN" status $grid --budget smoke --db "$dir/psl.db" > "$dir/status.txt" 2>&1
  ok "smoke: status shows the Slurm job" grep -q "^slurm: job(s) $job" "$dir/status.txt"
  # Per task: Slurm's start and end (1 s resolution; kept MinJobAge = 300 s after the job) against the local
  # pool's wall time per cell (spawn to exit), both with 2 cells at a time.
  python3 - "$t0" "$t_first" "$t_end" "$t_local" "$dir/tasks.txt" "$dir/local.log" <<'PY' | tee "$dir/overhead.txt" >&2
import datetime, re, sys
t0, first, end, local = map(float, sys.argv[1:5])
ts = lambda s: datetime.datetime.fromisoformat(s).timestamp()
tasks = [ts(m[1]) - ts(m[0]) for m in re.findall(r"StartTime=(\S+) EndTime=(\S+)", open(sys.argv[5]).read())]
cells = [float(x) for x in re.findall(r"^done .* in ([0-9.]+) s$", open(sys.argv[6]).read(), re.M)]
slurm_mean, local_mean = sum(tasks) / len(tasks), sum(cells) / len(cells)
print(f"slurm-test: overhead: `run` to the first task's worker running {first - t0:.1f} s; per cell "
      f"{slurm_mean:.1f} s as a Slurm task ({len(tasks)} tasks) vs {local_mean:.1f} s in the local pool "
      f"({len(cells)} cells): {slurm_mean - local_mean:+.1f} s; whole grid {end - t0:.0f} s through Slurm vs "
      f"{local:.0f} s in the local pool (--jobs 2)")
PY
}

test_scancel() {
  local dir=$WORK/scancel grid=$WORK/scancel/grid.yaml job task
  write_grid "$grid" faults_scancel "  method: [random]\n  task: [RS-Lift]\n  seed: [0, 1, 2]" \
    "  train_episodes: 8\n  random.debug_sleep_s: 1.0"
  job=$(submit "$grid" "$dir")
  wait_for 120 has_running "$job"
  task=$(running_task "$job")
  ok "scancel: a task runs" test -n "$task"
  # Cancel only once the task's cell has a checkpoint to resume from (a fixed sleep was too short at high load).
  local id
  id=$(q "$dir/psl.db" "SELECT cell_id FROM slurm_tasks WHERE job_id = '$job' AND task_id = ${task##*_}")
  ok "scancel: the task's cell checkpoints" wait_for 300 test -s "$dir/results/checkpoints/$id/random_progress.txt"
  scancel "$task"
  wait_for 600 job_gone "$job"
  collect "$grid" "$dir"
  ok "scancel: the cancelled cell is interrupted" eq "$(q "$dir/psl.db" "SELECT COUNT(*) FROM cells WHERE status = 'interrupted'")" 1
  job=$(submit "$grid" "$dir")
  ok "scancel: the resubmit has one task" eq "$(q "$dir/psl.db" "SELECT n_tasks FROM slurm_jobs WHERE job_id = '$job'")" 1
  wait_for 600 job_gone "$job"
  collect "$grid" "$dir"
  ok "scancel: all done" eq "$(q "$dir/psl.db" "SELECT COUNT(*) FROM cells WHERE status = 'done'")" 3
  ok "scancel: nothing lost or doubled (5 points, 8 training episodes per cell)" eq \
    "$(q "$dir/psl.db" "SELECT COUNT(*) FROM curve") $(q "$dir/psl.db" "SELECT COUNT(*) FROM episodes WHERE phase = 'train'")" "15 24"
  ok "scancel: the cancelled cell resumed" eq \
    "$(q "$dir/psl.db" "SELECT COUNT(*) FROM metrics WHERE key = 'random.resumed_at_episode'")" 1
}

checkpoint_past() { # TRAINER_JSON EPISODE: the learner's checkpoint is at EPISODE or later
  python3 -c "import json,sys; sys.exit(0 if json.load(open('$1'))['episode'] >= $2 else 1)" 2>/dev/null
}
test_requeue() {
  local dir=$WORK/requeue grid=$WORK/requeue/grid.yaml job task id ckpt
  # e2e.horizon 0 (the task's own 25-step episodes): 480 episodes take ~45 s on an idle core, so the task still runs
  # long after its first checkpoint (episode 24). With 24 episodes the fast learner finished within ~3 s, before
  # the requeue could reach it (CI, 2026-12-18).
  write_grid "$grid" faults_requeue "  method: [e2e]\n  task: [RS-Lift]\n  seed: [0]" \
    "  train_episodes: 480\n  eval_every: 24\n  eval_episodes: 1\n  rl.threads: 1\n  e2e.horizon: 0"
  job=$(submit "$grid" "$dir")
  id=$(q "$dir/psl.db" "SELECT cell_id FROM slurm_tasks WHERE job_id = '$job'")
  ckpt=$dir/results/checkpoints/$id/ckpt/trainer.json
  ok "requeue: the learner reaches a checkpoint past episode 0" wait_for 300 checkpoint_past "$ckpt" 24
  task=$(running_task "$job")
  ok "requeue: its task still runs" test -n "$task"
  scontrol requeue "$task"
  wait_for 600 job_gone "$job"
  collect "$grid" "$dir"
  ok "requeue: done after two attempts" eq "$(q "$dir/psl.db" "SELECT status, attempts FROM cells")" "done|2"
  local second; second=$(shard_of "$id" "$dir")/attempt-0002.db
  ok "requeue: attempt 2 resumed (its first training episode is past 0, no evaluation at 0)" eq \
    "$(q "$second" "SELECT MIN(ep_index) > 0 FROM episodes WHERE phase = 'train'")|$(q "$second" "SELECT COUNT(*) FROM curve WHERE episodes = 0")" "1|0"
  "$BIN" run "$grid" --db "$dir/local.db" > "$dir/local.log" 2>&1
  ok "requeue: the curve equals an uninterrupted local run" eq "$(curve_of "$dir/psl.db" "$id")" "$(curve_of "$dir/local.db" "$id")"
}

test_usr1() {
  local dir=$WORK/usr1 grid=$WORK/usr1/grid.yaml job task
  write_grid "$grid" faults_usr1 "  method: [random]\n  task: [RS-Lift]\n  seed: [0]" \
    "  train_episodes: 8\n  random.debug_sleep_s: 1.0"
  job=$(submit "$grid" "$dir")
  wait_for 120 has_running "$job"
  task=$(running_task "$job")
  # Signal only once the worker is up and has a checkpoint: a USR1 during the binary's start (seconds at high
  # load, before the worker's handler exists) ends the attempt by the default SIGTERM action, without requeue.
  local id
  id=$(q "$dir/psl.db" "SELECT cell_id FROM slurm_tasks WHERE job_id = '$job' AND task_id = ${task##*_}")
  ok "usr1: the task's cell checkpoints" wait_for 300 test -s "$dir/results/checkpoints/$id/random_progress.txt"
  # What Slurm sends kSlurmSignalLeadS before the time limit (--signal=B:USR1@120): USR1 to the batch shell.
  scancel --signal=USR1 --batch "$task"
  wait_for 600 job_gone "$job"
  collect "$grid" "$dir"
  ok "usr1: the task requeued itself and finished (2 attempts)" eq "$(q "$dir/psl.db" "SELECT status, attempts FROM cells")" "done|2"
  ok "usr1: the log says why" grep -q "near the time limit: requeueing" "$dir"/results/logs/*.log
  ok "usr1: nothing lost or doubled" eq "$(q "$dir/psl.db" "SELECT COUNT(*) FROM curve") $(q "$dir/psl.db" "SELECT COUNT(*) FROM episodes WHERE phase = 'train'")" "5 8"
}

node_state() { sinfo --noheader --nodes=pslnode --format=%t; }
no_running() { [ -z "$(running_task "$1")" ]; }
test_drain() {
  local dir=$WORK/drain grid=$WORK/drain/grid.yaml job
  write_grid "$grid" faults_drain "  method: [random]\n  task: [RS-Lift]\n  seed: [0, 1, 2, 3]" \
    "  train_episodes: 6\n  random.debug_sleep_s: 1.0"
  job=$(submit "$grid" "$dir")
  wait_for 120 has_running "$job"
  scontrol update NodeName=pslnode State=DRAIN Reason=slurm-test
  local pending; pending=$(squeue --me --noheader --array --states=PENDING -j "$job" | wc -l)
  wait_for 300 no_running "$job"   # the running tasks finish ...
  sleep 12                           # ... and two scheduling passes later the pending ones still wait
  ok "drain: the node is drained (sinfo: drain)" eq "$(node_state)" drain
  ok "drain: tasks that ran before the drain finished, the $pending others wait" eq \
    "$(squeue --me --noheader --array --states=RUNNING -j "$job" | wc -l) $(queued_tasks "$job")" "0 $pending"
  scontrol update NodeName=pslnode State=RESUME
  wait_for 600 job_gone "$job"
  collect "$grid" "$dir"
  ok "drain: after resume all done, each once" eq \
    "$(q "$dir/psl.db" "SELECT COUNT(*) FROM cells WHERE status = 'done' AND attempts = 1")" 4
}

test_truncate() {
  local dir=$WORK/truncate grid=$WORK/truncate/grid.yaml job id shard
  write_grid "$grid" faults_truncate "  method: [random]\n  task: [RS-Lift]\n  seed: [0, 1]" "  train_episodes: 4"
  job=$(submit "$grid" "$dir")
  wait_for 600 job_gone "$job"
  id=$(q "$dir/psl.db" "SELECT cell_id FROM slurm_tasks WHERE job_id = '$job' AND task_id = 0")
  shard=$(shard_of "$id" "$dir")/attempt-0001.db
  truncate -s $(( $(stat -c %s "$shard") / 2 )) "$shard"
  collect "$grid" "$dir"
  ok "truncate: collect exits 1" eq $? 1
  ok "truncate: it names the shard" grep -q "NOT MERGED.*$shard" "$dir/collect.log"
  ok "truncate: that cell is not done, the other is" eq \
    "$(q "$dir/psl.db" "SELECT status FROM cells WHERE id = '$id'") $(q "$dir/psl.db" "SELECT COUNT(*) FROM cells WHERE status = 'done'")" "interrupted 1"
  job=$(submit "$grid" "$dir")
  wait_for 600 job_gone "$job"
  collect "$grid" "$dir"
  ok "truncate: the rerun starts over and completes the cell" eq \
    "$(q "$dir/psl.db" "SELECT status FROM cells WHERE id = '$id'")|$(q "$dir/psl.db" "SELECT COUNT(*) FROM curve WHERE cell_id = '$id'")" "done|3"
}

main() {
  [ -x "$BIN" ] || { log "no binary $BIN (make build first)"; exit 2; }
  tests/slurm/start_cluster.sh "$PSL_SLURM_DIR" || { log "the cluster did not start"; exit 1; }
  trap cleanup EXIT
  # shellcheck disable=SC1091
  . "$PSL_SLURM_DIR/env.sh"
  for t in "${TESTS[@]}"; do
    CURRENT=$t
    rm -rf "${WORK:?}/$t"
    mkdir -p "$WORK/$t"
    log "---- $t ----"
    local start=$SECONDS
    "test_$t"
    log "---- $t: $((SECONDS - start)) s"
  done
  for f in "${FAILURES[@]}"; do log "FAILED: $f"; done
  echo "slurm: $PASSED passed, $FAILED failed"
  [ "$FAILED" = 0 ]
}

main

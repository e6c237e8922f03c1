#!/usr/bin/python3
"""Writes every figure for one experiment of the psl-harness store (what `psl-harness plot GRID` runs):

  curves.{png,pdf}       success vs training episodes, one panel per task, one line per group
  aggregate.{png,pdf}    IQM and mean over tasks with 95% stratified bootstrap CIs, per group
  profile.{png,pdf}      performance profiles (run-score distributions)
  improvement.{png,pdf}  probability of improvement between groups that share tasks
  sweep_<key>.{png,pdf}  final success against each ablation axis of the grid, paper numbers beside ours
  learner.{png,pdf}      learner diagnostics (saturation, overestimation, TD error, gradient norm), DrQ-v2 cells

A group is a method plus the values of the grid's ablation axes. Usage:
  make_figures.py --db results/psl.db --experiment noise_ablation [--budget quick] --out DIR [--paper CSV ...]
Exit status: 0 on success, 2 for bad input (no such database or experiment, nothing finished to plot).
"""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import ablations  # noqa: E402
import aggregates  # noqa: E402
import curves  # noqa: E402
import learner  # noqa: E402
import store  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--db", required=True, help="SQLite store written by psl-harness run")
    p.add_argument("--experiment", required=True, help="grid name (experiments.name)")
    p.add_argument("--budget", help="only cells run at this budget (default: all stored cells of the grid)")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--paper", nargs="*", default=[], help="paper CSVs (results/paper/*.csv) to show beside ours")
    p.add_argument("--reps", type=int, default=50000, help="bootstrap resamples for the aggregate CIs")
    p.add_argument("--cells", help="file with one cell id per line: only these cells (psl-harness plot passes the "
                                   "grid's current cells; default: every cell ever registered under the name)")
    p.add_argument("--defaults", help="JSON file {method: {key: default}}: the keys added after cells were stored, "
                                      "which stored configs leave out at their default (psl-harness plot passes them)")
    return p.parse_args(argv)


def read_ids(path):
    if path is None:
        return None
    try:
        with open(path) as f:
            return set(line.strip() for line in f if line.strip())
    except OSError as e:
        fail(f"--cells {path}: {e.strerror}")


def read_defaults(path):
    if path is None:
        return None
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        fail(f"--defaults {path}: {e.strerror}")
    except ValueError as e:
        fail(f"--defaults {path}: not JSON ({e})")


def fail(message):
    print(f"make_figures: {message}", file=sys.stderr)
    sys.exit(2)


def load_finished(args):
    """Cells with at least one curve point; exits 2 with a reason when there are none."""
    try:
        cells = store.load_cells(args.db, args.experiment, args.budget, read_ids(args.cells),
                                 read_defaults(args.defaults))
    except FileNotFoundError as e:
        fail(str(e))
    if not cells:
        budgets = store.stored_budgets(args.db, args.experiment)
        hint = f" (stored budgets: {', '.join(budgets)})" if budgets else " (run the grid first)"
        fail(f"{args.db}: no cells of experiment '{args.experiment}'"
                 + (f" at budget '{args.budget}'" if args.budget else "") + hint)
    finished = [c for c in cells if c.success]
    if not finished:
        fail(f"{args.db}: experiment '{args.experiment}' has {len(cells)} cells but none with "
                 "an evaluation point yet (see psl-harness status)")
    return cells, finished


def main(argv):
    args = parse_args(argv)
    cells, finished = load_finished(args)
    paper = store.load_paper(args.paper)
    by_method = store.varying_keys_by_method(finished)
    label_of = lambda c: store.group_label(c, by_method.get(c.method, []))  # noqa: E731
    rng = np.random.default_rng(0)
    written = []
    title = f"{args.experiment}: success rate vs training episodes (mean over seeds, 95% bootstrap band)"
    written += curves.plot_curves(finished, label_of, args.out, reps=2000, rng=rng, title=title)
    # Final-point figures use done cells only: a running cell's latest point is not its final one.
    done = [c for c in finished if c.status == "done"]
    strata = aggregates.final_strata(done, label_of)
    written += aggregates.plot_aggregates(strata, args.out, reps=args.reps, rng=rng, experiment=args.experiment)
    written += aggregates.plot_profiles(strata, args.out, reps=2000, rng=rng, experiment=args.experiment)
    written += aggregates.plot_improvement(strata, args.out, reps=2000, rng=rng, experiment=args.experiment) or []
    groups = store.varying_groups(finished)
    for axis in store.sweep_axes(finished):
        # Only the (method, task)s that sweep this axis: a method or task at one value would stand as a bar of
        # its own beside the others' sweep.
        swept = [c for c in done if axis[0] in groups.get((c.method, c.task), [])]
        if not swept:
            continue
        series_of = lambda c, axis=axis: store.group_label(  # noqa: E731
            c, [k for k in by_method.get(c.method, []) if k not in axis])
        written += ablations.plot_sweep(swept, axis, series_of, paper, args.out, rng=rng,
                                         experiment=args.experiment)
    written += learner.plot_learner(finished, label_of, args.db, args.out, experiment=args.experiment)
    skipped = len(cells) - len(finished)
    if skipped:
        print(f"make_figures: {skipped} of {len(cells)} cells have no evaluation point yet and are not shown")
    if len(done) < len(finished):
        print(f"make_figures: {len(finished) - len(done)} cells are not done: their curves are drawn so far, "
              "the final-point figures leave them out")
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""Learner diagnostics against training episodes, one row of panels per task, one color per group: evaluation
success, the share of saturated actions of the deterministic policy, the critic's overestimation at the first
evaluation state, TD error and the critic's gradient norm (methods/rl/README.md "Logged metrics"). Thin lines are
seeds, thick lines their mean. Written only for cells whose trainer recorded these metrics (DrQ-v2 learners).
"""

import numpy as np

from figure_io import EPISODES_LABEL, group_colors, plt, save
from store import load_metrics

# (metric key, panel title); "success" is the curve itself.
PANELS = [
    ("success", "eval success rate"),
    ("eval.action_saturation", "eval actions with |a| > 0.99"),
    ("eval.q_gap", "Q(s0) - (discounted return + tail)"),
    ("rl.td_error", "TD error |Q1 - target|"),
    ("rl.critic_grad_norm", "critic gradient norm"),
]


def series(cell, metrics, key):
    """(episodes, values) of one panel for one cell. A metric is recorded at every evaluation point from the one
    where it first exists (update metrics: from the first point after updates began) up to the newest one, so
    its values align with the curve's last points."""
    if key == "success":
        return cell.episodes, cell.success
    values = metrics.get(cell.id, {}).get(key, [])
    n = min(len(values), len(cell.episodes))
    return (cell.episodes[len(cell.episodes) - n:], values[len(values) - n:]) if n else ([], [])


def plot_learner(cells, label_of, db_path, out_dir, experiment=""):
    """Returns the written paths, or [] when no cell has learner metrics."""
    learners = [c for c in cells if len(c.episodes) > 1]
    if not learners:
        return []
    keys = [k for k, _ in PANELS if k != "success"]
    metrics = load_metrics(db_path, [c.id for c in learners], keys)
    learners = [c for c in learners if metrics.get(c.id)]
    if not learners:
        return []
    tasks = sorted(set(c.task for c in learners))
    colors = group_colors(set(label_of(c) for c in learners))
    fig, axes = plt.subplots(len(tasks), len(PANELS), figsize=(3.3 * len(PANELS), 2.7 * len(tasks)), squeeze=False)
    for row, task in enumerate(tasks):
        groups = {}
        for c in learners:
            if c.task == task:
                groups.setdefault(label_of(c), []).append(c)
        for col, (key, title) in enumerate(PANELS):
            ax = axes[row][col]
            for label in sorted(groups):
                runs = [series(c, metrics, key) for c in groups[label]]
                for x, y in runs:
                    ax.plot(x, y, color=colors[label], lw=0.6, alpha=0.45)
                xs = sorted(set(x for r in runs for x in r[0]))
                mean = [np.mean([y[list(x).index(e)] for x, y in runs if e in x]) for e in xs]
                ax.plot(xs, mean, color=colors[label], lw=1.8, label=f"{label} (n={len(runs)})")
            ax.set_title(f"{task}: {title}", fontsize=9)
            ax.grid(alpha=0.3)
            if row == len(tasks) - 1:
                ax.set_xlabel(EPISODES_LABEL, fontsize=8)
    axes[0][0].legend(fontsize=7, loc="best")
    fig.suptitle(f"{experiment}: learner diagnostics (thin: seeds, thick: mean)", fontsize=10)
    fig.tight_layout()
    return save(fig, out_dir, "learner")

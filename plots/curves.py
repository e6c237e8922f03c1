"""Success rate against training episodes: one panel per task, one line per group (method and ablation
setting), the mean over seeds with a 95% bootstrap band over seeds (paper Fig. 3 / Fig. C.2 style).

Planners (one evaluation point, no training) are drawn as a dashed horizontal line with their band; their dashes
interleave, so planners at the same level (often 1.0 or 0.0) all stay visible instead of the last one covering
the others.
"""

import math

import numpy as np
from matplotlib.ticker import MaxNLocator

import stats
from figure_io import EPISODES_LABEL, SUCCESS_LABEL, group_colors, plt, save


def seed_band(cells, reps, rng):
    """x (episodes), mean, low, high over the seeds that have a point at each x."""
    xs = sorted(set(x for c in cells for x in c.episodes))
    mean, low, high = [], [], []
    for x in xs:
        values = [c.success[c.episodes.index(x)] for c in cells if x in c.episodes]
        point, lo, hi = stats.stratified_bootstrap_ci([values], stats.mean, reps=reps, rng=rng)
        mean.append(point)
        low.append(lo)
        high.append(hi)
    return np.array(xs), np.array(mean), np.array(low), np.array(high)


def draw_panel(ax, task, groups, colors, reps, rng, x_max):
    """groups: label -> cells of this task with at least one curve point; x_max: the figure's episode axis end
    (the same in every panel, so a panel of planners alone spans the learners' training too)."""
    bands = {label: seed_band(groups[label], reps, rng) for label in sorted(groups)}
    levels = [label for label, band in bands.items() if len(band[0]) == 1]
    dash = 3.0
    for label, (x, m, lo, hi) in bands.items():
        name = label
        if label in levels:  # no training: a level line across the panel
            # dash on, (k-1) dashes off, shifted by one dash per planner: k equal levels alternate colours
            k, i = len(levels), levels.index(label)
            style = (dash * i, (dash, dash * max(1, k - 1)))
            ax.axhline(m[0], color=colors[label], ls=style, lw=1.8, label=name)
            ax.axhspan(lo[0], hi[0], color=colors[label], alpha=0.12, lw=0)
        else:
            ax.plot(x, m, color=colors[label], lw=1.8, marker="o", ms=3, label=name)
            ax.fill_between(x, lo, hi, color=colors[label], alpha=0.2, lw=0)
    seeds = sorted(set(len(cells) for cells in groups.values()))
    n = str(seeds[0]) if len(seeds) == 1 else f"{seeds[0]}-{seeds[-1]}"
    ax.set_title(f"{task} (n={n} seed{'' if n == '1' else 's'})")
    ax.xaxis.set_major_locator(MaxNLocator(nbins=5, integer=True))  # 4000-episode labels must not collide
    ax.set_xlim(0, x_max)
    ax.set_ylim(-0.03, 1.03)
    ax.grid(alpha=0.3)


def plot_curves(cells, label_of, out_dir, reps=2000, rng=None, title=None):
    """cells: CellResult list; label_of(cell) -> group label. Returns the written paths."""
    rng = np.random.default_rng(0) if rng is None else rng
    cells = [c for c in cells if c.episodes]
    tasks = sorted(set(c.task for c in cells))
    labels = sorted(set(label_of(c) for c in cells))
    colors = group_colors(labels)
    ncols = min(3, len(tasks))
    nrows = math.ceil(len(tasks) / ncols)
    x_max = max([max(c.episodes) for c in cells] + [1])
    fig, axes = plt.subplots(nrows, ncols, figsize=(max(7.5, 4.2 * ncols), 3.2 * nrows), squeeze=False)
    for ax, task in zip(axes.flat, tasks):
        groups = {}
        for c in cells:
            if c.task == task:
                groups.setdefault(label_of(c), []).append(c)
        draw_panel(ax, task, groups, colors, reps, rng, x_max)
    for ax in axes.flat[len(tasks):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(EPISODES_LABEL)
    for ax in axes[:, 0]:
        ax.set_ylabel(SUCCESS_LABEL)
    handles, names = [], []
    for ax in axes.flat:
        for h, n in zip(*ax.get_legend_handles_labels()):
            if n not in names:
                handles.append(h)
                names.append(n)
    fig.suptitle(title or "Success rate vs training episodes (mean over seeds, 95% bootstrap band)")
    fig.tight_layout()
    fig.legend(handles, names, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=min(3, len(names)),
               frameon=False)
    return save(fig, out_dir, "curves")

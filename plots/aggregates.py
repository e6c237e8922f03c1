"""Aggregates across tasks per group (rliable style, on final-evaluation success rates):
IQM and mean with 95% stratified bootstrap CIs, performance profiles (run-score distributions), and the
probability of improvement between groups.
"""

import itertools

import numpy as np

import stats
from figure_io import SUCCESS_LABEL, group_colors, plt, save
from store import FINAL_LABEL

MAX_POI_PAIRS = 12  # beyond this the probability-of-improvement figure stops being readable


def tasks_text(n):
    return f"{n} task" if n == 1 else f"{n} tasks"


def final_strata(cells, label_of):
    """label -> {task: [final success of each seed]} over cells with at least one curve point."""
    out = {}
    for c in cells:
        if c.success:
            out.setdefault(label_of(c), {}).setdefault(c.task, []).append(c.final_success())
    return out


def plot_aggregates(strata_by_label, out_dir, reps=50000, rng=None, experiment=""):
    """Two panels, IQM and mean, one interval per group."""
    rng = np.random.default_rng(0) if rng is None else rng
    labels = sorted(strata_by_label)
    colors = group_colors(labels)
    fig, axes = plt.subplots(1, 2, figsize=(9, 0.55 * len(labels) + 1.6), sharey=True)
    for ax, (name, statistic) in zip(axes, [("IQM", stats.iqm), ("Mean", stats.mean)]):
        for y, label in enumerate(labels):
            strata = list(strata_by_label[label].values())
            point, low, high = stats.stratified_bootstrap_ci(strata, statistic, reps=reps, rng=rng)
            ax.plot([low, high], [y, y], color=colors[label], lw=6, alpha=0.45, solid_capstyle="butt")
            ax.plot([point], [y], "|", color="k", ms=14, mew=2)
        ax.set_title(name)
        ax.set_xlim(-0.02, 1.02)
        ax.set_xlabel(f"{SUCCESS_LABEL} ({FINAL_LABEL})")
        ax.grid(axis="x", alpha=0.3)
    axes[0].set_yticks(range(len(labels)))
    axes[0].set_yticklabels([f"{label} ({tasks_text(len(strata_by_label[label]))})" for label in labels])
    axes[0].set_ylim(-0.6, len(labels) - 0.4)
    fig.suptitle(f"{experiment}: aggregate success over tasks, 95% stratified bootstrap CIs ({reps} reps)")
    fig.tight_layout()
    return save(fig, out_dir, "aggregate")


def plot_profiles(strata_by_label, out_dir, reps=2000, rng=None, experiment=""):
    """Run-score distributions: fraction of runs (seeds x tasks) whose success rate exceeds tau."""
    rng = np.random.default_rng(0) if rng is None else rng
    taus = np.linspace(0.0, 1.0, 101)
    labels = sorted(strata_by_label)
    colors = group_colors(labels)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for label in labels:
        strata = list(strata_by_label[label].values())
        statistic = lambda s: stats.run_score_distribution(s, taus)  # noqa: E731
        point, low, high = stats.stratified_bootstrap_ci(strata, statistic, reps=reps, rng=rng)
        ax.plot(taus, point, color=colors[label], lw=1.8, label=label)
        ax.fill_between(taus, low, high, color=colors[label], alpha=0.2, lw=0)
    ax.set_xlabel(f"{SUCCESS_LABEL} τ ({FINAL_LABEL})")
    ax.set_ylabel("fraction of runs with score > τ")
    ax.set_xlim(0, 1)
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    ax.set_title(f"{experiment}: performance profile\n(95% stratified bootstrap band)")
    fig.tight_layout()
    fig.legend(*ax.get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=min(2, len(labels)), frameon=False)
    return save(fig, out_dir, "profile")


def comparable_pairs(strata_by_label):
    """(a, b, common tasks) for every pair of groups that share at least one task; a is the group with the higher
    mean on those tasks, so each bar reads P(better > worse) (a tie keeps alphabetical order)."""
    def mean_on(label, tasks):
        return float(np.mean([np.mean(strata_by_label[label][t]) for t in tasks]))

    pairs = []
    for a, b in itertools.combinations(sorted(strata_by_label), 2):
        common = sorted(set(strata_by_label[a]) & set(strata_by_label[b]))
        if common:
            if mean_on(b, common) > mean_on(a, common):
                a, b = b, a
            pairs.append((a, b, common))
    return pairs[:MAX_POI_PAIRS]


def plot_improvement(strata_by_label, out_dir, reps=2000, rng=None, experiment=""):
    """P(A > B) with 95% CIs for each pair of groups on their common tasks; None if no pair exists."""
    rng = np.random.default_rng(0) if rng is None else rng
    pairs = comparable_pairs(strata_by_label)
    if not pairs:
        return None
    names = [f"P({a} > {b}), {tasks_text(len(t))}" for a, b, t in pairs]
    fig, ax = plt.subplots(figsize=(4 + 0.075 * max(len(n) for n in names), 0.5 * len(pairs) + 1.5))
    for y, (a, b, tasks) in enumerate(pairs):
        xa = [strata_by_label[a][t] for t in tasks]
        xb = [strata_by_label[b][t] for t in tasks]
        point, low, high = stats.probability_of_improvement_ci(xa, xb, reps=reps, rng=rng)
        ax.plot([low, high], [y, y], color="tab:blue", lw=6, alpha=0.45, solid_capstyle="butt")
        ax.plot([point], [y], "|", color="k", ms=14, mew=2)
    ax.axvline(0.5, color="gray", ls="--", lw=1)
    ax.set_yticks(range(len(pairs)))
    ax.set_yticklabels(names)
    ax.set_ylim(-0.6, len(pairs) - 0.4)
    ax.set_xlim(-0.02, 1.02)
    ax.set_xlabel(f"probability of improvement ({FINAL_LABEL})")
    ax.set_title(f"{experiment}: probability of improvement\n(95% stratified independent bootstrap CIs)")
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    return save(fig, out_dir, "improvement")

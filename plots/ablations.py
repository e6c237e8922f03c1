"""Ablation sweeps: final success against one grid axis (pose noise sigma for Table 3, camera view for
Fig. C.1, stage termination for Sec. 5.2), one series per remaining group, mean over seeds (and tasks) with a
95% stratified bootstrap CI, and the paper's printed number beside ours where it has one.
"""

import numpy as np

import stats
from figure_io import SUCCESS_LABEL, group_colors, key_label, plt, save
from store import FINAL_LABEL, format_value, same_value


def sweep_values(cells, axis):
    """The axis values (tuples, one value per key of the axis): numbers in numeric order, other values in the
    grid's order (cells come in cell order)."""
    values = {}
    for c in cells:
        value = tuple(c.params[k] for k in axis)
        values.setdefault(json_key(value), value)
    items = list(values.values())
    if all(isinstance(v[0], (int, float)) and not isinstance(v[0], bool) for v in items):
        return sorted(items, key=lambda v: v[0])
    return items


def json_key(value):
    return repr([(type(v).__name__, v) for v in value])


def at_value(cell, axis, value):
    return all(same_value(cell.params[k], str(v)) for k, v in zip(axis, value))


def paper_point(paper, method, tasks, axis, value):
    """The paper's number for this method at the axis value, when it prints one for the (single) task shown and
    names the axis's first key."""
    if len(tasks) != 1:
        return None
    hits = [p for p in paper if p.method == method and p.task in tasks and axis[0] in p.setting
            and all(same_value(v, p.setting[k]) for k, v in zip(axis, value) if k in p.setting)]
    return hits[0] if len(hits) == 1 else None


def plot_sweep(cells, axis, series_of, paper, out_dir, reps=20000, rng=None, experiment=""):
    """cells with a final score; axis: the keys that move together (one key, or a zip group);
    series_of(cell) -> series label (method + the other ablation keys)."""
    rng = np.random.default_rng(0) if rng is None else rng
    cells = [c for c in cells if c.success and all(k in c.params for k in axis)]
    values = sweep_values(cells, axis)
    series = sorted(set(series_of(c) for c in cells))
    colors = group_colors(series)
    numeric = not isinstance(values[0][0], str)
    width = 0.8 / len(series)
    fig, ax = plt.subplots(figsize=(max(5.5, 1.3 * len(values) + 2.5), 4))
    paper_drawn = False
    for i, label in enumerate(series):
        offset = (i - (len(series) - 1) / 2) * (0.08 if numeric else width)
        labelled = False
        for j, value in enumerate(values):
            mine = [c for c in cells if series_of(c) == label and at_value(c, axis, value)]
            if not mine:
                continue
            by_task = {}
            for c in mine:
                by_task.setdefault(c.task, []).append(c.final_success())
            point, low, high = stats.stratified_bootstrap_ci(list(by_task.values()), stats.mean, reps=reps, rng=rng)
            x = j + offset
            # The legend entry goes with the series' first drawn value (it may have none at the first).
            legend = None if labelled else label
            labelled = True
            if numeric:
                ax.errorbar([x], [point], yerr=[[point - low], [high - point]], fmt="o", color=colors[label],
                            capsize=4, label=legend)
            else:
                ax.bar([x], [point], width=width * 0.9, color=colors[label], alpha=0.75, label=legend)
                ax.errorbar([x], [point], yerr=[[point - low], [high - point]], fmt="none", ecolor="k", capsize=4)
            ref = paper_point(paper, mine[0].method, set(by_task), axis, value)
            if ref is not None:
                ax.plot([x], [ref.mean], marker="D", mfc="none", mec="k", ms=8, ls="none",
                        label=None if paper_drawn else "paper (printed mean)")
                paper_drawn = True
        if numeric:
            xs, ys = [], []
            for j, value in enumerate(values):
                mine = [c.final_success() for c in cells if series_of(c) == label and at_value(c, axis, value)]
                if mine:
                    xs.append(j + offset)
                    ys.append(np.mean(mine))
            ax.plot(xs, ys, color=colors[label], lw=1.2, alpha=0.7)
    ax.set_xticks(range(len(values)))
    ax.set_xticklabels([", ".join(format_value(x) for x in v) for v in values])
    ax.set_xlabel(", ".join(key_label(k) for k in axis))
    ax.set_ylabel(f"{SUCCESS_LABEL} ({FINAL_LABEL})")
    ax.set_ylim(-0.03, 1.08)
    ax.grid(axis="y", alpha=0.3)
    tasks = sorted(set(c.task for c in cells))
    ax.set_title(f"{experiment}: {', '.join(axis)} on {', '.join(tasks)}\nmean over seeds, 95% bootstrap CI",
                 fontsize=10)
    fig.tight_layout()
    fig.legend(*ax.get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=min(3, len(series) + 1), frameon=False)
    return save(fig, out_dir, "sweep_" + axis[0].replace(".", "_"))

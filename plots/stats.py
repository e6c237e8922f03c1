"""Aggregate statistics for few-seed RL results, after rliable (Agarwal et al., NeurIPS 2021).

Scores are success rates in [0, 1]. A score set is a list of *strata*, one 1-D array per task holding one
score per run (seed); tasks may have different run counts. Every statistic also accepts batched strata of
shape (reps, n_runs) and then returns one value per rep, which is how the bootstrap evaluates thousands of
resamples at once.

Definitions (rliable/metrics.py, rliable/library.py):
- mean: mean over tasks of the per-task mean over runs.
- IQM: the 25% trimmed mean of all runs x tasks scores pooled (scipy.stats.trim_mean(x, 0.25, axis=None)).
- run-score distribution (performance profile): fraction of all pooled scores strictly above tau.
- probability of improvement P(X > Y): mean over tasks of the mean over run pairs of S(x, y), with S = 1 if
  x > y, 1/2 on a tie, 0 otherwise (the Mann-Whitney U over n_x * n_y).
- stratified bootstrap: each rep draws runs with replacement separately within every task; the CI is the
  percentile interval of the statistic over reps.
"""

import numpy as np

TRIM = 0.25  # IQM trims this fraction from each end


def _as_strata(strata):
    """Float arrays, one per task; rejects empty input with a message that says what was empty."""
    out = [np.asarray(s, dtype=float) for s in strata]
    if not out:
        raise ValueError("no tasks: the score set is empty")
    for i, s in enumerate(out):
        if s.shape[-1] == 0:
            raise ValueError(f"task {i} has no runs")
    return out


def mean(strata):
    """Mean over tasks of each task's mean over runs."""
    strata = _as_strata(strata)
    return np.mean([s.mean(axis=-1) for s in strata], axis=0)


def iqm(strata):
    """Interquartile mean of all scores pooled: drop the lowest and highest 25%, average the rest."""
    pooled = np.sort(np.concatenate(_as_strata(strata), axis=-1), axis=-1)
    n = pooled.shape[-1]
    cut = int(TRIM * n)  # same rounding as scipy.stats.trim_mean
    return pooled[..., cut:n - cut].mean(axis=-1)


def run_score_distribution(strata, taus):
    """Fraction of pooled scores strictly greater than each tau; shape (..., len(taus))."""
    pooled = np.concatenate(_as_strata(strata), axis=-1)
    taus = np.asarray(taus, dtype=float)
    return (pooled[..., None, :] > taus[:, None]).mean(axis=-1)


def probability_of_improvement(x_strata, y_strata):
    """P(X > Y): per task, the chance that a random run of X beats a random run of Y (ties count 1/2)."""
    x_strata, y_strata = _as_strata(x_strata), _as_strata(y_strata)
    if len(x_strata) != len(y_strata):
        raise ValueError(f"X has {len(x_strata)} tasks but Y has {len(y_strata)}")
    per_task = []
    for x, y in zip(x_strata, y_strata):
        diff = x[..., :, None] - y[..., None, :]
        per_task.append(((diff > 0) + 0.5 * (diff == 0)).mean(axis=(-2, -1)))
    return np.mean(per_task, axis=0)


def stratified_resample(strata, reps, rng):
    """`reps` stratified bootstrap resamples: a list of (reps, n_m) arrays, runs drawn within each task."""
    out = []
    for s in _as_strata(strata):
        idx = rng.integers(0, s.shape[-1], size=(reps, s.shape[-1]))
        out.append(s[idx])
    return out


def percentile_interval(samples, confidence=0.95):
    """The (low, high) percentile interval of bootstrap samples."""
    tail = 100.0 * (1.0 - confidence) / 2.0
    low, high = np.percentile(samples, [tail, 100.0 - tail], axis=0)
    return low, high


def stratified_bootstrap_ci(strata, statistic, reps=50000, confidence=0.95, rng=None):
    """Point estimate and 95% percentile CI of `statistic` under the stratified bootstrap.

    Returns (point, low, high); for a statistic with vector output (a profile) each is an array.
    """
    rng = np.random.default_rng(0) if rng is None else rng
    point = statistic(strata)
    low, high = percentile_interval(statistic(stratified_resample(strata, reps, rng)), confidence)
    return point, low, high


def probability_of_improvement_ci(x_strata, y_strata, reps=2000, confidence=0.95, rng=None):
    """P(X > Y) and its CI, resampling X and Y independently within each task (StratifiedIndependentBootstrap)."""
    rng = np.random.default_rng(0) if rng is None else rng
    point = probability_of_improvement(x_strata, y_strata)
    xs = stratified_resample(x_strata, reps, rng)
    ys = stratified_resample(y_strata, reps, rng)
    low, high = percentile_interval(probability_of_improvement(xs, ys), confidence)
    return point, low, high

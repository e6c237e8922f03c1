"""Reads one experiment's results from the psl-harness SQLite store (schema: harness/README.md, "Store").

Only the public tables are used: experiment_cells (which cells belong to a grid), cells (method, task, seed,
canonical config JSON, status) and curve (one row per evaluation point). The database is opened read-only.
"""

import csv
import dataclasses
import json
import os
import sqlite3


# Evaluation points averaged into a cell's final success (harness/report_table.h kFinalPoints).
FINAL_POINTS = 3
FINAL_LABEL = f"final: mean of last {FINAL_POINTS} evaluations"


@dataclasses.dataclass
class CellResult:
    """One stored cell of the experiment and its learning curve."""
    id: str
    method: str
    task: str
    seed: int
    status: str
    params: dict        # every declared parameter of the method (config["params"])
    budget: str         # config["budget"]["name"]
    episodes: list      # training episodes at each evaluation point, ascending
    success: list       # success rate at each evaluation point, in [0, 1]

    def final_success(self):
        """The headline number, as `psl-harness table` computes it: the mean success rate of the last
        FINAL_POINTS evaluation points (fewer when the curve is shorter), or None without points."""
        if not self.success:
            return None
        last = self.success[-FINAL_POINTS:]
        return sum(last) / len(last)


def open_read_only(db_path):
    if not os.path.exists(db_path):
        raise FileNotFoundError(f"{db_path}: no such database (run the grid first: psl-harness run GRID --db {db_path})")
    return sqlite3.connect(f"file:{db_path}?mode=ro", uri=True)


def load_cells(db_path, experiment, budget=None, ids=None, defaults=None):
    """The stored cells of `experiment`, with their curves: all of them, or only those run at `budget`, or only
    those whose id is in `ids` (the grid's current cells: a cell registered by an earlier version of the grid
    file stays in the store but is no longer the grid's; a cell another grid ran and registered is the grid's
    too when its id is in `ids`). `defaults` ({method: {key: value}}) fills in the keys added to a method after
    cells were stored, which a stored config leaves out at their default (harness/README.md, "Cell ids")."""
    con = open_read_only(db_path)
    if ids is None:
        members = "(SELECT cell_id FROM experiment_cells WHERE experiment = ?)"
        arg = experiment
    else:
        members = "(SELECT value FROM json_each(?))"
        arg = json.dumps(sorted(ids))
    try:
        rows = con.execute(
            "SELECT c.id, c.method, c.task, c.seed, c.status, c.config FROM cells c "
            f"WHERE c.id IN {members} ORDER BY (SELECT e.cell_index FROM experiment_cells e "
            "WHERE e.experiment = ? AND e.cell_id = c.id) NULLS LAST, c.id", (arg, experiment)).fetchall()
        cells = {}
        for cid, method, task, seed, status, config_text in rows:
            config = json.loads(config_text)
            name = config.get("budget", {}).get("name", "")
            if budget is not None and name != budget:
                continue
            params = dict((defaults or {}).get(method, {}))
            params.update(config.get("params", {}))
            cells[cid] = CellResult(cid, method, task, int(seed), status, params, name, [], [])
        points = con.execute(
            f"SELECT k.cell_id, k.episodes, k.success_rate FROM curve k WHERE k.cell_id IN {members} "
            "ORDER BY k.cell_id, k.episodes", (arg,))
        for cid, episodes, success in points:
            if cid in cells:
                cells[cid].episodes.append(int(episodes))
                cells[cid].success.append(float(success))
    finally:
        con.close()
    return list(cells.values())


def load_metrics(db_path, cell_ids, keys):
    """{cell_id: {key: [value at each evaluation point, in step order]}} for the learner metrics `keys` (the
    trainer records them once per evaluation point, keyed by agent step)."""
    con = open_read_only(db_path)
    out = {cid: {} for cid in cell_ids}
    try:
        marks = ",".join("?" * len(keys))
        for cid in cell_ids:
            rows = con.execute(f"SELECT key, value FROM metrics WHERE cell_id = ? AND key IN ({marks}) ORDER BY step",
                               (cid, *keys)).fetchall()
            for key, value in rows:
                out[cid].setdefault(key, []).append(float(value))
    finally:
        con.close()
    return out


def stored_budgets(db_path, experiment):
    """Budget names under which cells of `experiment` are stored (for a helpful error message)."""
    con = open_read_only(db_path)
    try:
        rows = con.execute(
            "SELECT DISTINCT json_extract(c.config, '$.budget.name') FROM experiment_cells e "
            "JOIN cells c ON c.id = e.cell_id WHERE e.experiment = ?", (experiment,)).fetchall()
    finally:
        con.close()
    return sorted(r[0] for r in rows if r[0] is not None)


def varying_groups(cells):
    """{(method, task): sorted keys that take more than one value there}, for the pairs that sweep any key. A key
    whose value differs only between methods (two defaults of a shared key) or only between tasks (a per-task
    setting zipped with the task axis) is no axis."""
    values = {}
    for c in cells:
        for k, v in c.params.items():
            values.setdefault((c.method, c.task, k), set()).add(json.dumps(v))
    groups = {}
    for (method, task, k), vs in values.items():
        if len(vs) > 1:
            groups.setdefault((method, task), set()).add(k)
    return {pair: sorted(keys) for pair, keys in groups.items()}


def varying_keys(cells):
    """The grid's ablation axes: keys that take more than one value within one (method, task), sorted."""
    return sorted(set(k for keys in varying_groups(cells).values() for k in keys))


def varying_keys_by_method(cells):
    """{method: the ablation keys that method sweeps on some task}: a key one method sweeps does not split another
    method's series (tableC2 sweeps psl's place pre-pose, which saycan declares too)."""
    out = {}
    for (method, _), keys in varying_groups(cells).items():
        out.setdefault(method, set()).update(keys)
    return {m: sorted(keys) for m, keys in out.items()}


def sweep_axes(cells):
    """The sweeps to draw: groups of ablation keys whose values move together in every (method, task) that sweeps
    them (a zip group such as seq.place with seq.place_dz is one axis, not two figures), first key sorted."""
    keys = varying_keys(cells)
    def together(a, b):
        pairs = set((json.dumps(c.params.get(a)), json.dumps(c.params.get(b))) for c in cells
                    if a in c.params and b in c.params)
        return len(set(x for x, _ in pairs)) == len(pairs) == len(set(y for _, y in pairs))
    axes = []
    for k in keys:
        for axis in axes:
            if all(together(k, other) for other in axis):
                axis.append(k)
                break
        else:
            axes.append([k])
    return [tuple(axis) for axis in axes]


def group_label(cell, keys):
    """'method' or 'method key=value ...' for the ablation keys this cell's method declares; a key in the method's
    own namespace loses the prefix ('psl stage_termination=timeout', not 'psl psl.stage_termination=timeout')."""
    def short(k):
        return k[len(cell.method) + 1:] if k.startswith(cell.method + ".") else k
    parts = [f"{short(k)}={format_value(cell.params[k])}" for k in keys if k in cell.params]
    return cell.method + (" " + " ".join(parts) if parts else "")


def format_value(value):
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


@dataclasses.dataclass
class PaperNumber:
    """One number the paper prints (results/paper/*.csv)."""
    label: str
    method: str
    task: str
    setting: dict       # harness key -> value as text
    mean: float
    spread: float       # None when the paper prints none
    source: str         # file name


def load_paper(paths):
    """Rows of the given paper CSV files; '#' lines are comments."""
    numbers = []
    for path in paths:
        with open(path, newline="") as f:
            lines = [line for line in f if not line.startswith("#")]
        for row in csv.DictReader(lines):
            setting = {}
            for pair in filter(None, row["setting"].split(";")):
                key, _, value = pair.partition("=")
                setting[key.strip()] = value.strip()
            spread = float(row["spread"]) if row["spread"].strip() else None
            numbers.append(PaperNumber(row["paper_label"], row["method"], row["task"], setting,
                                       float(row["mean"]), spread, os.path.basename(path)))
    return numbers


def same_value(param_value, text):
    """True when a stored parameter value equals a paper setting written as text (numbers compared as numbers)."""
    try:
        return float(param_value) == float(text)
    except (TypeError, ValueError):
        return str(param_value) == text

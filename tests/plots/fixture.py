"""Writes a small psl-harness store (the public schema of harness/README.md, "Store") for the plot tests.

Test data, not results: two methods on two tasks, three seeds, a pose-noise axis; the learner has a
four-point curve, the planner a single evaluation point.
"""

import json
import sqlite3

SCHEMA = """
CREATE TABLE schema_version(version INTEGER);
CREATE TABLE experiments(name TEXT PRIMARY KEY, description TEXT, grid_path TEXT, budget TEXT, grid_yaml TEXT,
                         created_at REAL);
CREATE TABLE experiment_cells(experiment TEXT, cell_id TEXT, cell_index INTEGER, PRIMARY KEY(experiment, cell_id));
CREATE TABLE cells(id TEXT PRIMARY KEY, experiment TEXT, method TEXT, task TEXT, seed INTEGER, config TEXT,
                   status TEXT, attempts INTEGER, error TEXT, host TEXT, pid INTEGER, heartbeat REAL,
                   started_at REAL, ended_at REAL, code_version TEXT);
CREATE TABLE curve(cell_id TEXT, episodes INTEGER, env_steps INTEGER, wall_s REAL, success_rate REAL,
                   return_mean REAL, stages_mean REAL, n_eval INTEGER, PRIMARY KEY(cell_id, episodes));
CREATE TABLE episodes(cell_id TEXT, phase TEXT, ep_index INTEGER, at_episode INTEGER, success INTEGER,
                      ep_return REAL, length INTEGER, stages_completed INTEGER, PRIMARY KEY(cell_id, phase, ep_index));
CREATE TABLE metrics(cell_id TEXT, key TEXT, step INTEGER, value REAL, PRIMARY KEY(cell_id, key, step));
"""

EXPERIMENT = "synthetic_fixture"
SIGMAS = [0.0, 0.025, 0.1, 0.5]
SEEDS = [0, 1, 2]
TASKS = ["RS-Can", "RS-Lift"]


def learner_curve(seed, sigma):
    """Four evaluation points that rise to a level set by sigma and the seed."""
    top = max(0.0, 1.0 - 2 * sigma - 0.1 * seed)
    return [(e, top * e / 300.0) for e in (0, 100, 200, 300)]


def write(path, tasks=TASKS, sigmas=SIGMAS, seeds=SEEDS):
    """Writes the fixture store to `path` (a new file)."""
    con = sqlite3.connect(path)
    con.executescript(SCHEMA)
    con.execute("INSERT INTO schema_version VALUES (1)")
    con.execute("INSERT INTO experiments VALUES (?, 'plot test fixture', 'none.yaml', 'smoke', '', 0)", (EXPERIMENT,))
    index = 0
    for method in ("psl", "saycan"):
        for task in tasks:
            for sigma in sigmas:
                for seed in seeds:
                    cid = f"{method}-{task}-{sigma}-{seed}"
                    config = {"schema": 1, "method": method, "task": task, "seed": seed,
                              "params": {"seq.pose_noise_sigma": sigma, f"{method}.only": 1,
                                         "rl.hidden_dim": 256 if method == "psl" else 1024},
                              "budget": {"name": "smoke"}}
                    con.execute("INSERT INTO cells (id, experiment, method, task, seed, config, status) "
                                "VALUES (?, ?, ?, ?, ?, ?, 'done')",
                                (cid, EXPERIMENT, method, task, seed, json.dumps(config, sort_keys=True)))
                    con.execute("INSERT INTO experiment_cells VALUES (?, ?, ?)", (EXPERIMENT, cid, index))
                    index += 1
                    points = learner_curve(seed, sigma) if method == "psl" else [(0, max(0.0, 0.9 - 4 * sigma - 0.1 * seed))]
                    for episodes, success in points:
                        con.execute("INSERT INTO curve VALUES (?, ?, ?, 0, ?, 0, 0, 10)",
                                    (cid, episodes, episodes * 50, success))
    con.commit()
    con.close()

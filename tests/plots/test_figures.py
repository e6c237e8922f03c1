"""The figure scripts run end to end on a small fixture store and write non-empty PNG and PDF files."""

import os
import sqlite3
import subprocess
import sys
import tempfile
import types
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PLOTS = os.path.join(HERE, "..", "..", "plots")
sys.path.insert(0, HERE)
sys.path.insert(0, PLOTS)
import fixture  # noqa: E402
import store  # noqa: E402

PAPER_CSV = os.path.join(HERE, "..", "..", "results", "paper", "table3.csv")


class FiguresTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.db = os.path.join(cls.tmp.name, "fixture.db")
        fixture.write(cls.db)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def run_script(self, *args):
        env = dict(os.environ, MPLBACKEND="Agg")
        return subprocess.run([sys.executable, os.path.join(PLOTS, "make_figures.py"), "--db", self.db, *args],
                              capture_output=True, text=True, env=env, timeout=300)

    def test_final_success_is_the_mean_of_the_last_three_points(self):
        cell = store.CellResult(id="x", method="psl", task="RS-Lift", seed=0, status="done", params={},
                                budget="quick", episodes=[0, 1, 2, 3, 4], success=[0.0, 1.0, 1.0, 0.1, 0.7])
        self.assertAlmostEqual(cell.final_success(), 0.6)
        cell.success, cell.episodes = [0.4, 0.8], [0, 1]
        self.assertAlmostEqual(cell.final_success(), 0.6)
        cell.success, cell.episodes = [], []
        self.assertIsNone(cell.final_success())

    def test_store_reads_cells_curves_and_axes(self):
        cells = store.load_cells(self.db, fixture.EXPERIMENT)
        self.assertEqual(len(cells), 2 * len(fixture.TASKS) * len(fixture.SIGMAS) * len(fixture.SEEDS))
        psl = [c for c in cells if c.method == "psl"]
        self.assertEqual(psl[0].episodes, [0, 100, 200, 300])
        self.assertEqual(store.varying_keys(cells), ["seq.pose_noise_sigma"])
        self.assertEqual(store.load_cells(self.db, fixture.EXPERIMENT, budget="quick"), [])
        self.assertEqual(store.stored_budgets(self.db, fixture.EXPERIMENT), ["smoke"])
        # ids: only the grid's current cells (an older version of the grid registered others under its name)
        kept = store.load_cells(self.db, fixture.EXPERIMENT, ids={cells[0].id, cells[3].id})
        self.assertEqual([c.id for c in kept], [cells[0].id, cells[3].id])
        # a cell that another grid ran and registered is this grid's too when its id is one of the grid's
        con = sqlite3.connect(self.db)
        con.execute("INSERT INTO cells (id, experiment, method, task, seed, config, status) "
                    "VALUES ('z', 'other', 'psl', 'RS-Can', 9, '{\"budget\":{\"name\":\"smoke\"}}', 'done')")
        con.execute("INSERT INTO experiment_cells VALUES ('other', 'z', 0)")
        con.execute("INSERT INTO curve VALUES ('z', 0, 0, 0, 0.5, 0, 0, 10)")
        con.commit()
        con.close()
        shared = store.load_cells(self.db, fixture.EXPERIMENT, ids={cells[0].id, "z"})
        self.assertEqual([c.id for c in shared], [cells[0].id, "z"])
        self.assertEqual(shared[1].success, [0.5])
        self.assertNotIn("z", [c.id for c in store.load_cells(self.db, fixture.EXPERIMENT)])
        # a key added after cells were stored is missing from their configs: defaults fill it in, and a stored
        # value wins over the default
        filled = store.load_cells(self.db, fixture.EXPERIMENT, ids={cells[0].id}, defaults={cells[0].method: {"k": 1}})
        self.assertEqual(filled[0].params.get("k"), 1)
        self.assertEqual(filled[0].params.get("seq.pose_noise_sigma"), cells[0].params.get("seq.pose_noise_sigma"))
        kept_value = store.load_cells(self.db, fixture.EXPERIMENT, ids={cells[0].id},
                                      defaults={cells[0].method: {"seq.pose_noise_sigma": -1}})
        self.assertEqual(kept_value[0].params["seq.pose_noise_sigma"], cells[0].params["seq.pose_noise_sigma"])

    def test_a_setting_that_changes_only_with_the_task_is_no_axis(self):
        def cell(task, params):
            return types.SimpleNamespace(method="psl", task=task, params=params)
        per_task = [cell("RS-Lift", {"rl.stddev_schedule": "a"}), cell("RS-Can", {"rl.stddev_schedule": "b"})]
        self.assertEqual(store.varying_keys(per_task), [])
        swept = per_task + [cell("RS-Can", {"rl.stddev_schedule": "c"})]
        self.assertEqual(store.varying_keys(swept), ["rl.stddev_schedule"])

    def test_a_sweep_of_one_method_splits_only_its_series_and_a_zip_is_one_axis(self):
        # tableC2: psl sweeps the place pre-pose (two zipped keys) on Assembly; saycan declares the keys too.
        def cell(method, task, place, dz):
            return types.SimpleNamespace(method=method, task=task, params={"seq.place": place, "seq.place_dz": dz})
        cells = [cell("psl", "MW-Assembly", "fixed", 0.0), cell("psl", "MW-Assembly", "held", -0.02),
                 cell("psl", "MW-BinPick", "fixed", 0.0), cell("saycan", "MW-Assembly", "fixed", 0.0)]
        self.assertEqual(store.varying_keys_by_method(cells), {"psl": ["seq.place", "seq.place_dz"]})
        self.assertEqual(store.varying_groups(cells), {("psl", "MW-Assembly"): ["seq.place", "seq.place_dz"]})
        self.assertEqual(store.sweep_axes(cells), [("seq.place", "seq.place_dz")])
        crossed = [cell("psl", "T", p, d) for p in ("fixed", "held") for d in (0.0, -0.02)]
        self.assertEqual(store.sweep_axes(crossed), [("seq.place",), ("seq.place_dz",)])

    def test_improvement_pairs_read_better_over_worse(self):
        import aggregates
        strata = {"e2e": {"RS-Can": [0.0, 0.1], "RS-Lift": [0.0]}, "psl": {"RS-Can": [1.0, 0.9]},
                  "random": {"RS-Door": [0.0]}}
        self.assertEqual(aggregates.comparable_pairs(strata), [("psl", "e2e", ["RS-Can"])])
        tie = {"a": {"T": [0.5]}, "b": {"T": [0.5]}}
        self.assertEqual(aggregates.comparable_pairs(tie), [("a", "b", ["T"])])

    def test_group_label_drops_the_methods_own_prefix(self):
        cell = types.SimpleNamespace(method="psl", task="RS-Can",
                                     params={"psl.stage_termination": "timeout", "seq.pose_noise_sigma": 0.1})
        self.assertEqual(store.group_label(cell, ["psl.stage_termination", "seq.pose_noise_sigma"]),
                         "psl stage_termination=timeout seq.pose_noise_sigma=0.1")

    def test_every_figure_is_written(self):
        out = os.path.join(self.tmp.name, "figs")
        result = self.run_script("--experiment", fixture.EXPERIMENT, "--out", out, "--reps", "500",
                                 "--paper", PAPER_CSV)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("curves", "aggregate", "profile", "improvement", "sweep_seq_pose_noise_sigma"):
            for ext in ("png", "pdf"):
                path = os.path.join(out, f"{name}.{ext}")
                self.assertTrue(os.path.isfile(path), path)
                self.assertGreater(os.path.getsize(path), 1000, path)
        self.assertIn("curves.png", result.stdout)

    def test_cells_file_selects_the_cells_drawn(self):
        ids = os.path.join(self.tmp.name, "ids.txt")
        cells = store.load_cells(self.db, fixture.EXPERIMENT)
        with open(ids, "w") as f:
            f.write("\n".join(c.id for c in cells if c.method == "psl") + "\n")
        out = os.path.join(self.tmp.name, "figs_psl")
        result = self.run_script("--experiment", fixture.EXPERIMENT, "--out", out, "--reps", "200", "--cells", ids)
        self.assertEqual(result.returncode, 0, result.stderr)
        missing = self.run_script("--experiment", fixture.EXPERIMENT, "--out", out, "--cells", ids + ".missing")
        self.assertEqual(missing.returncode, 2)
        self.assertIn("--cells", missing.stderr)

    def test_unknown_experiment_is_a_clear_error(self):
        result = self.run_script("--experiment", "no_such_grid", "--out", os.path.join(self.tmp.name, "x"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("no cells of experiment 'no_such_grid'", result.stderr)

    def test_missing_database_is_a_clear_error(self):
        result = subprocess.run([sys.executable, os.path.join(PLOTS, "make_figures.py"), "--db", "/nonexistent.db",
                                 "--experiment", "x", "--out", self.tmp.name], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertIn("/nonexistent.db: no such database", result.stderr)

    def test_paper_csvs_parse(self):
        numbers = store.load_paper([PAPER_CSV])
        self.assertEqual(len(numbers), 10)
        psl = [n for n in numbers if n.method == "psl" and n.setting["seq.pose_noise_sigma"] == "0.1"]
        self.assertEqual((psl[0].mean, psl[0].spread), (0.75, 0.07))


if __name__ == "__main__":
    unittest.main()

"""plots/stats.py against cases small enough to compute by hand."""

import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "plots"))
import stats  # noqa: E402


class IqmTest(unittest.TestCase):
    def test_eight_scores_drop_two_from_each_end(self):
        # sorted 1..8, cut int(0.25 * 8) = 2 each side -> mean(3, 4, 5, 6) = 4.5
        self.assertAlmostEqual(stats.iqm([[8, 1, 7, 2, 6, 3, 5, 4]]), 4.5)

    def test_pools_runs_across_tasks(self):
        # pooled 0, 0, 0.2, 0.4, 0.6, 1, 1, 1 -> middle four 0.2, 0.4, 0.6, 1 -> 0.55
        self.assertAlmostEqual(stats.iqm([[0, 0.2, 1, 1], [0, 0.4, 0.6, 1]]), 0.55)

    def test_ten_scores_use_scipy_rounding(self):
        # cut int(2.5) = 2 -> indices 2..7 of 0..9 -> mean 4.5; an outlier at the top does not move it
        self.assertAlmostEqual(stats.iqm([list(range(9)) + [1000]]), 4.5)

    def test_batched_matches_one_at_a_time(self):
        batch = [np.array([[0, 1, 1, 1], [0, 0, 0, 1]])]
        np.testing.assert_allclose(stats.iqm(batch), [1.0, 0.0])


class MeanTest(unittest.TestCase):
    def test_mean_of_task_means_weights_tasks_equally(self):
        # task means 1.0 (one run) and 0.25 (four runs) -> 0.625, not the pooled 0.4
        self.assertAlmostEqual(stats.mean([[1.0], [0, 0, 0, 1]]), 0.625)

    def test_empty_input_is_rejected(self):
        with self.assertRaisesRegex(ValueError, "task 1 has no runs"):
            stats.mean([[1.0], []])


class ProbabilityOfImprovementTest(unittest.TestCase):
    def test_hand_computed_pairs(self):
        # x = (1, 0), y = (0, 0): pairs (1,0) (1,0) win, (0,0) (0,0) tie -> (1 + 1 + .5 + .5) / 4 = 0.75
        self.assertAlmostEqual(stats.probability_of_improvement([[1, 0]], [[0, 0]]), 0.75)

    def test_averages_over_tasks(self):
        # task 1: x always wins (1.0); task 2: x always loses (0.0) -> 0.5
        self.assertAlmostEqual(stats.probability_of_improvement([[1, 1], [0]], [[0], [1, 1]]), 0.5)

    def test_identical_scores_give_one_half(self):
        self.assertAlmostEqual(stats.probability_of_improvement([[0.2, 0.7, 1]], [[0.2, 0.7, 1]]), 0.5)

    def test_mismatched_tasks_are_rejected(self):
        with self.assertRaisesRegex(ValueError, "X has 2 tasks but Y has 1"):
            stats.probability_of_improvement([[1], [1]], [[0]])


class BootstrapTest(unittest.TestCase):
    def test_stratification_keeps_each_task_fixed(self):
        # Tasks [0, 0] and [1, 1]: every stratified resample has mean exactly 0.5. A pooled bootstrap
        # would often draw only zeros or only ones.
        point, low, high = stats.stratified_bootstrap_ci([[0, 0], [1, 1]], stats.mean, reps=2000)
        self.assertEqual((point, low, high), (0.5, 0.5, 0.5))

    def test_two_runs_span_the_whole_range(self):
        # resampled means of (0, 1) are 0 (p 1/4), 0.5 (1/2), 1 (1/4) -> 95% interval [0, 1]
        point, low, high = stats.stratified_bootstrap_ci([[0, 1]], stats.mean, reps=4000)
        self.assertEqual((point, low, high), (0.5, 0.0, 1.0))

    def test_resample_draws_within_each_task(self):
        rng = np.random.default_rng(3)
        a, b = stats.stratified_resample([[1, 2, 3], [10, 20]], reps=50, rng=rng)
        self.assertEqual(a.shape, (50, 3))
        self.assertEqual(b.shape, (50, 2))
        self.assertTrue(set(a.ravel()) <= {1, 2, 3} and set(b.ravel()) <= {10, 20})

    def test_improvement_ci_is_certain_when_x_always_wins(self):
        point, low, high = stats.probability_of_improvement_ci([[1, 1, 1]], [[0, 0.5]], reps=500)
        self.assertEqual((point, low, high), (1.0, 1.0, 1.0))


class ProfileTest(unittest.TestCase):
    def test_fraction_strictly_above_tau(self):
        # pooled 0, 0.5, 1: above 0 -> 2/3, above 0.5 -> 1/3 (strict), above 1 -> 0
        np.testing.assert_allclose(stats.run_score_distribution([[0, 0.5], [1]], [0, 0.5, 1]), [2 / 3, 1 / 3, 0])


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/python3
"""validation/suite/profiles.py against hand-made profiles: the binning and its normalisation,
the dip statistic and its interval, and the ensemble comparison on synthetic ensembles whose
truth is known (a heap's triangle profile with a dip, an excess or a wider footprint, and
independent noise per seed). What this does not check: the noise of real heaps, which the dip
suite's own test (test_profile_comparison.py) takes from real runs."""
import pathlib
import sys
import unittest

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "validation"))
from suite import profiles  # noqa: E402

U = profiles.folded_bins()


def triangle(dip=0.0, excess=0.0, width=0.3, plateau=0.0):
    """A heap's folded profile: p ~ min(1, (1 - |u|) / (1 - plateau)) for |u| < 1 (a triangle, or a
    flat top out to `plateau`), times (1 - dip b + excess b) with the bump b = max(0, 1 - |u| /
    width), normalised so that the unfolded profile integrates to 1."""
    bump = np.clip(1 - U / width, 0, None)
    p = np.clip(np.minimum(1, (1 - U) / (1 - plateau)), 0, None) * (1 - dip * bump + excess * bump)
    unfolded_integral = (p[0] + 2 * p[1:].sum()) * profiles.BIN_U
    return p / unfolded_integral


def noisy(profile, seeds, rng, noise=0.08):
    """Each seed's profile: the truth times independent 8% noise per bin (heaps' force chains)."""
    return [profile * (1 + noise * rng.standard_normal(len(profile))) for _ in range(seeds)]


def runs(profile_list, rng, half_width=1.0, height=0.35, spread=0.02):
    return [{"profile": p, "half_width": half_width * (1 + spread * rng.standard_normal()),
             "height": height * (1 + spread * rng.standard_normal())} for p in profile_list]


class Binning(unittest.TestCase):
    def test_folded_profile_by_hand(self):
        # Load centre at x = 1 (R = 2): contacts at u = 0, +0.1, -0.1 and +1.0.
        floor = [(1.0, 2.0), (1.2, 1.0), (0.8, 3.0), (3.0, 4.0)]
        self.assertAlmostEqual(profiles.load_centre(floor), (2 + 1.2 + 2.4 + 12) / 10)
        p = profiles.folded_profile(floor, 1.0, 2.0)
        w = profiles.BIN_U
        self.assertAlmostEqual(p[0], 2 / 10 / w)
        self.assertAlmostEqual(p[1], 0.5 * (1 + 3) / 10 / w)  # u = 0.1 and -0.1, folded
        self.assertAlmostEqual(p[10], 0.5 * 4 / 10 / w)
        self.assertAlmostEqual((p[0] + 2 * p[1:].sum()) * w, 1.0)  # the whole load

    def test_contacts_beyond_the_range_are_left_out_but_count_in_the_load(self):
        p = profiles.folded_profile([(0.0, 1.0), (10.0, 1.0)], 0.0, 1.0)
        self.assertAlmostEqual(p[0] * profiles.BIN_U, 0.5)


class Dip(unittest.TestCase):
    def test_dip_of_a_known_profile(self):
        p = np.array([0.8, 1.0, 0.9, 0.5])
        self.assertAlmostEqual(profiles.dip(p), 0.2)
        self.assertEqual(profiles.dip(np.array([1.0, 0.9, 0.5])), 0.0)

    def test_a_dip_of_a_fifth_is_found_and_a_peaked_heap_has_none(self):
        rng = np.random.default_rng(1)
        truth = triangle(dip=0.2, plateau=0.5)
        self.assertAlmostEqual(profiles.dip(truth), 0.2)
        d = profiles.dip_with_interval(noisy(truth, 8, rng))
        self.assertEqual(d["verdict"], "dip")
        self.assertLess(d["low_x"], 0.2)  # the intervals hold the truth
        self.assertGreater(d["high_x"], 0.2)
        self.assertLess(d["low"], 0.2)
        self.assertGreater(d["high"], 0.2)
        self.assertEqual(profiles.dip_with_interval(noisy(triangle(), 8, rng))["verdict"], "no dip")

    def test_flat_tops_without_a_dip_are_rarely_called_dips(self):
        # The false-dip rate of the verdict on flat tops, where the plain D's interval fails: at
        # most 6 in 60 (10%, against its nominal 5%) over three widths of the flat top.
        rng = np.random.default_rng(2)
        false_dips = plain_false_dips = 0
        for plateau in (0.3, 0.5, 0.7):
            for _ in range(20):
                d = profiles.dip_with_interval(noisy(triangle(plateau=plateau), 8, rng), rng=rng, draws=500)
                false_dips += d["verdict"] == "dip"
                plain_false_dips += d["low"] > 0
        self.assertLessEqual(false_dips, 6)
        self.assertGreater(plain_false_dips, 12)  # why the verdict is not the plain D's

    def test_the_smallest_dip_the_verdict_finds(self):
        # A flat top with 8% noise per bin: a dip of 0.2 is found in 99 of 100 such ensembles
        # (above), so the scan stops at 0.2 or below, and not at the first step.
        rng = np.random.default_rng(3)
        found = profiles.smallest_found_dip(noisy(triangle(plateau=0.5), 8, rng))
        self.assertGreaterEqual(found, 0.1)
        self.assertLessEqual(found, 0.2)
        self.assertAlmostEqual(profiles.dip(profiles.with_central_dip(triangle(plateau=0.5), 0.3)), 0.3)

    def test_one_seed_gives_no_interval(self):
        d = profiles.dip_with_interval([triangle()])
        self.assertEqual(d["verdict"], "too few seeds")


class Compare(unittest.TestCase):
    def setUp(self):
        self.rng = np.random.default_rng(7)
        self.a = runs(noisy(triangle(), 8, self.rng), self.rng)

    def test_accepts_a_second_ensemble_of_the_same_heap(self):
        b = runs(noisy(triangle(), 8, self.rng), self.rng)
        self.assertFalse(profiles.compare(self.a, b)["differ"])

    def test_rejects_a_twenty_percent_central_dip(self):
        b = runs(noisy(triangle(dip=0.2), 8, self.rng), self.rng)
        c = profiles.compare(self.a, b)
        self.assertTrue(c["profile"]["rejects"], c)

    def test_rejects_a_thirty_percent_central_excess(self):
        b = runs(noisy(triangle(excess=0.3), 8, self.rng), self.rng)
        self.assertTrue(profiles.compare(self.a, b)["profile"]["rejects"])

    def test_the_smallest_p_of_few_seeds(self):
        # Two ensembles of 5 that could not be more apart: their p is the smallest the permutation
        # can give, 2 / C(10, 5) = 0.0079, above 0.01 / 3: 5 seeds a side can never reject.
        a = runs([triangle()] * 5, self.rng, spread=0.0)
        b = [{**r, "profile": triangle(excess=0.5), "half_width": 1.5, "height": 0.7} for r in a]
        for r, k in zip(a + b, range(10)):
            r["half_width"] += 1e-3 * k  # no ties, so T is largest for the true labelling only
            r["height"] += 1e-3 * k
        c = profiles.compare(a, b)
        self.assertAlmostEqual(profiles.smallest_p(5, 5), 2 / 252)
        self.assertLess(abs(c["half_width"]["p"] - profiles.smallest_p(5, 5)), 0.003, c)
        self.assertFalse(c["differ"])
        self.assertLess(profiles.smallest_p(8, 8), profiles.ALPHA / 3)

    def test_rejects_a_ten_percent_wider_heap(self):
        b = runs(noisy(triangle(), 8, self.rng), self.rng, half_width=1.1)
        c = profiles.compare(self.a, b)
        self.assertTrue(c["half_width"]["rejects"], c)
        self.assertTrue(c["differ"])


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/python3
"""profiles.compare on real ensembles: two independent ensembles of the same case, 16 pours of
1000 heptagons each (validation/results/dip_n1000/measured: seeds 1-16 and 17-32, the dip
suite's point source), are accepted as the same; the second, changed by a 20% central dip, a 30%
central excess (each the bump 1 - |u| / 0.3, the load kept) or a 10% wider footprint, is
rejected. The noise is the heaps' own: their force chains and the few floor contacts in a bin.
What it does not check: changes smaller than these (the test's power at 16 seeds: the dip is
rejected at p ~ 0.001 against the 0.0033 the comparison needs), nor other shapes of change;
test_profiles.py checks the same comparison on synthetic ensembles of known truth."""
import json
import pathlib
import sys
import unittest

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "validation"))
from suite import profiles  # noqa: E402

RECORDS = ROOT / "validation/results/dip_n1000/measured"
U = profiles.folded_bins()


def ensemble(seeds):
    runs = []
    for seed in seeds:
        r = json.loads((RECORDS / f"point_seed{seed}.json").read_text())
        runs.append({"profile": profiles.folded_profile(r["floor"], r["load_centre"], r["half_width"]),
                     "half_width": r["half_width"], "height": r["height"]})
    return runs


def changed(runs, dip=0.0, excess=0.0, wider=1.0, width=0.3):
    """Each run's profile times (1 - dip b + excess b), b = max(0, 1 - |u| / width), rescaled so
    that the load within the folded range is what it was; its half-width times `wider`."""
    bump = np.clip(1 - U / width, 0, None)
    out = []
    for r in runs:
        p = np.asarray(r["profile"])
        q = p * (1 - dip * bump + excess * bump)
        q *= (p[0] + 2 * p[1:].sum()) / (q[0] + 2 * q[1:].sum())
        out.append({**r, "profile": q, "half_width": r["half_width"] * wider})
    return out


class RealEnsembles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.a, cls.b = ensemble(range(1, 17)), ensemble(range(17, 33))

    def test_the_records_are_two_ensembles_of_one_case(self):
        keys = set()
        for seed in range(1, 33):
            r = json.loads((RECORDS / f"point_seed{seed}.json").read_text())
            self.assertEqual(r["variables"]["seed"], str(seed))
            keys.add((r["case_sha256"], tuple(sorted((k, v) for k, v in r["variables"].items() if k != "seed"))))
        self.assertEqual(len(keys), 1, keys)

    def test_accepts_a_second_ensemble_of_the_same_case(self):
        c = profiles.compare(self.a, self.b)
        self.assertFalse(c["differ"], c)

    def test_rejects_a_twenty_percent_central_dip(self):
        c = profiles.compare(self.a, changed(self.b, dip=0.2))
        self.assertTrue(c["profile"]["rejects"], c)

    def test_rejects_a_thirty_percent_central_excess(self):
        c = profiles.compare(self.a, changed(self.b, excess=0.3))
        self.assertTrue(c["profile"]["rejects"], c)

    def test_rejects_a_ten_percent_wider_heap(self):
        c = profiles.compare(self.a, changed(self.b, wider=1.1))
        self.assertTrue(c["half_width"]["rejects"], c)
        self.assertTrue(c["differ"])


if __name__ == "__main__":
    unittest.main()

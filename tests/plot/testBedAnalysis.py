#!/usr/bin/python3
# Known-answer tests of plotBed's analyses: pressure-drop spectrum (Welch), bubbles (regions,
# diameter, rise velocity, frequency), bed height; on synthetic arrays, no case needed.
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(HERE, "..", "..", "bin"))

from plotting import bedHeight, bubbles, spectrum, verdict   # noqa: E402

NX, NY = 40, 80
CELL = 0.0025                          # m, square cells of the 0.1 x 0.2 m grid below
GRID = {"gridCellsX": NX, "gridCellsY": NY, "domainMinX": 0.0, "domainMaxX": NX * CELL,
        "domainMinY": 0.0, "domainMaxY": NY * CELL}


def bed(surface_row=60, eps_bed=0.42):
    """(NY, NX) void fraction: a bed of eps_bed below row surface_row, freeboard eps 1."""
    a = np.full((NY, NX), 1.0)
    a[:surface_row] = eps_bed
    return a


def disk(a, ci, cj, r_cells, eps=0.95):
    """a with eps in the cells whose centre lies within r_cells of cell (ci, cj)'s centre,
    in integer cell units: a shift of (ci, cj) shifts exactly the same set of cells."""
    j, i = np.mgrid[0:NY, 0:NX]
    a = a.copy()
    a[(i - ci) ** 2 + (j - cj) ** 2 < r_cells ** 2] = eps
    return a


class SpectrumTest(unittest.TestCase):
    def signal(self, f0, n=20000, dt=1e-3, seed=3):
        rng = np.random.default_rng(seed)
        t = (np.arange(n) + 1) * dt
        return t, 1000 + 80 * np.sin(2 * np.pi * f0 * t) + 40 * rng.standard_normal(n)

    def test_dominant_frequency_within_one_bin(self):
        # 3.1 Hz sinusoid over noise of half its amplitude, 20 s at 1 kHz: segments of
        # 4096 samples (20000/4 = 5000 rounded down to a power of two), bins of
        # 1000/4096 = 0.244 Hz; the peak of a Hann-windowed sinusoid is the bin nearest
        # f0, noise may move it by one: tolerance one bin
        t, y = self.signal(3.1)
        sp = spectrum.pressure_spectrum({"time": t, "pressureDrop": y}, None)
        self.assertEqual(sp["segmentLength"], 4096)
        self.assertAlmostEqual(sp["frequencyResolution"], 1000 / 4096, delta=1e-12)
        self.assertLessEqual(abs(sp["dominantFrequency"] - 3.1), sp["frequencyResolution"])
        # --from drops the start: a 40 Hz start-up oscillation in the first 5 s does not count
        y2 = y + np.where(t < 5, 500 * np.sin(2 * np.pi * 40 * t), 0)
        sp = spectrum.pressure_spectrum({"time": t, "pressureDrop": y2}, 5.0)
        self.assertLessEqual(abs(sp["dominantFrequency"] - 3.1), sp["frequencyResolution"])
        self.assertGreaterEqual(sp["from"], 5.0)

    def test_uneven_sampling_resampled(self):
        t, y = self.signal(2.0)
        jitter = t + np.random.default_rng(5).uniform(-2e-4, 2e-4, t.size)
        sp = spectrum.pressure_spectrum(
            {"time": jitter, "pressureDrop": 1000 + 80 * np.sin(2 * np.pi * 2.0 * jitter)},
            None)
        self.assertTrue(sp["resampled"])
        self.assertLessEqual(abs(sp["dominantFrequency"] - 2.0), sp["frequencyResolution"])

    def test_welch_as_scipy(self):
        try:
            from scipy.signal import welch
        except ImportError:
            self.skipTest("python3-scipy not installed: no reference Welch")
        t, y = self.signal(3.1, n=5000)
        f, p, _ = spectrum.welch(y, 1000.0, 1024)
        fr, pr = welch(y, 1000.0, nperseg=1024)
        # the same estimator (periodic Hann, half overlap, constant detrend, density,
        # one-sided): equal to rounding of the FFT sums
        self.assertTrue(np.allclose(f, fr, rtol=0, atol=1e-12))
        self.assertTrue(np.allclose(p, pr, rtol=1e-10, atol=0))

    def test_too_short(self):
        t = np.arange(20) * 1e-3
        with self.assertRaisesRegex(Exception, "20 samples"):
            spectrum.pressure_spectrum({"time": t, "pressureDrop": np.sin(t)}, None)


class BubbleTest(unittest.TestCase):
    R_CELLS = 6.0                      # disk radius: 6 cells = 15 mm
    SHIFT = 4                          # cell rows per write interval
    DT = 0.05                          # s between write times

    def rising(self):
        """A disk of eps 0.95 rising SHIFT rows per DT through the bed, 4 write times."""
        times = []
        for k in range(4):
            a = disk(bed(), 20, 15 + self.SHIFT * k, self.R_CELLS)
            times.append((1.0 + k * self.DT, "%g" % k, {"alpha": a.ravel()}))
        return times

    def test_rising_disk(self):
        times = self.rising()
        yc = (np.arange(NY) + 0.5) * CELL
        # frequency height between the 2nd and 3rd centroids (rows 19 and 23)
        height = 0.5 * (yc[19] + yc[23])
        st = bubbles.bubble_statistics(GRID, times, 0.8, height)
        # one bubble each time: the freeboard (eps 1 > 0.8) touches the top and is left out
        self.assertEqual([p["count"] for p in st["perTime"]], [1, 1, 1, 1])
        # diameter: every cell whose centre lies in the disk is within R + h/sqrt(2) of its
        # centre, every cell within R - h/sqrt(2) has its centre in it, so
        # pi (R - h/sqrt 2)^2 <= A <= pi (R + h/sqrt 2)^2, |d - 2R| <= sqrt(2) h
        r = self.R_CELLS * CELL
        for p in st["perTime"]:
            self.assertLessEqual(abs(p["bubbles"][0]["diameter"] - 2 * r), np.sqrt(2) * CELL)
            # the disk is symmetric about its centre cell: the centroid is that cell's centre
            self.assertAlmostEqual(p["bubbles"][0]["x"], 20.5 * CELL, delta=1e-12)
        # the same cells SHIFT rows higher each time: rise velocity SHIFT h / DT = 0.2 m/s,
        # exact to rounding
        self.assertEqual(len(st["rises"]), 3)
        for rise in st["rises"]:
            self.assertAlmostEqual(rise["riseVelocity"], self.SHIFT * CELL / self.DT,
                                   delta=1e-12)
        # one crossing of the height in the 0.15 s spanned: 6.67 per second
        self.assertEqual(st["crossings"], 1)
        self.assertAlmostEqual(st["frequency"], 1 / (3 * self.DT), delta=1e-9)

    def test_no_match_downwards_or_far(self):
        # a bubble lower than before, or more than 2 diameters away, is not the same one
        b = [{"x": 0.05, "y": 0.05, "diameter": 0.01}]
        self.assertEqual(bubbles.match(b, [{"x": 0.05, "y": 0.04, "diameter": 0.01}]), [])
        self.assertEqual(bubbles.match(b, [{"x": 0.05, "y": 0.071, "diameter": 0.01}]), [])
        self.assertEqual(bubbles.match(b, [{"x": 0.05, "y": 0.069, "diameter": 0.01}]),
                         [(0, 0)])

    def test_connectivity_and_minimum_size(self):
        a = bed()
        a[10, 10] = a[11, 11] = 0.95               # diagonal neighbours: two regions
        labels, n = bubbles.label_regions(a[:60] > 0.8)
        self.assertEqual(n, 2)
        a[30:32, 5:7] = 0.95                       # 2 x 2 cells: the smallest bubble
        a[30, 30:33] = 0.95                        # 3 cells in a row: too small
        xc = (np.arange(NX) + 0.5) * CELL
        yc = (np.arange(NY) + 0.5) * CELL
        found = bubbles.find_bubbles(a, xc, yc)
        self.assertEqual([b["cells"] for b in found], [4])
        # eps above the threshold only: at --bubble-threshold 0.96 the 0.95 cells are bed
        self.assertEqual(bubbles.find_bubbles(a, xc, yc, threshold=0.96), [])


class BedHeightTest(unittest.TestCase):
    def test_uniform_bed(self):
        # eps 0.4 in rows 0..59, freeboard above: surface at the top of row 59 = 0.15 m,
        # solids mass centre at half of it (uniform solids), both to rounding
        a = bed(60, 0.4).ravel()
        self.assertAlmostEqual(bedHeight.bed_surface(GRID, a), 60 * CELL, delta=1e-12)
        self.assertAlmostEqual(bedHeight.mass_centre(GRID, a), 30 * CELL, delta=1e-12)
        # a row of mean eps just below 0.9 on top still counts as bed
        b = bed(60, 0.4)
        b[60] = 0.89
        self.assertAlmostEqual(bedHeight.bed_surface(GRID, b.ravel()), 61 * CELL, delta=1e-12)


class RegimeTest(unittest.TestCase):
    """The verdict's regime on hand-made bubble series of the 10-cm-wide grid: the
    thresholds are SLUG_WIDTH_FRACTION (2/3 of the width) and SLUG_TIME_SHARE (1/4)."""
    S = dict(GRID, superficialVelocity=0.9, uMf=0.3)
    WIDTH = NX * CELL

    def series(self, diameters):
        """One write time per entry: the bubbles of those diameters (None: no bubble)."""
        return {"perTime": [{"time": 2 + 0.025 * k, "count": 0 if d is None else len(d),
                             "bubbles": [] if d is None else [{"diameter": x} for x in d]}
                            for k, d in enumerate(diameters)]}

    def test_regimes(self):
        small, slug = 0.2 * self.WIDTH, 0.7 * self.WIDTH
        # below u_mf: a fixed bed, whatever the fields show
        self.assertEqual(verdict.regime(dict(self.S, superficialVelocity=0.2), self.series([[small]]))[0],
                         "fixed bed")
        self.assertEqual(verdict.regime(self.S, self.series([None, None]))[0], "no bubbles")
        # small bubbles, one slug in 5 write times (20% < 25%): bubbling
        self.assertEqual(verdict.regime(self.S, self.series([[small], [small, slug], [small], None,
                                                             [small]]))[0], "bubbling")
        # a slug at 2 of 5 write times (40%): slugging; the slug limit is 2/3 of the width
        self.assertEqual(verdict.regime(self.S, self.series([[slug], [small], [slug], None,
                                                             [small]]))[0], "slugging")
        just_below = 0.66 * self.WIDTH
        self.assertEqual(verdict.regime(self.S, self.series([[just_below]] * 4))[0], "bubbling")
        # --from leaves out the write times before it: slugs at 3 of 10 (30%), all before
        # 2.075 s
        st = self.series([[slug]] * 3 + [[small]] * 7)
        self.assertEqual(verdict.regime(self.S, st)[0], "slugging")
        self.assertEqual(verdict.regime(self.S, st, t_from=2.075)[0], "bubbling")


class FrequencyVerdictTest(unittest.TestCase):
    def test_resolution(self):
        # 15.6 Hz with 7.8-Hz bins (0.5 s of a 1-kHz series, 128-sample segments): 2 bins,
        # not resolved; 2.7 Hz with 0.244-Hz bins: 11 bins, resolved; 4 bins is the limit
        self.assertFalse(verdict.resolved({"dominantFrequency": 15.6, "frequencyResolution": 7.8}))
        self.assertTrue(verdict.resolved({"dominantFrequency": 2.7, "frequencyResolution": 0.244}))
        self.assertTrue(verdict.resolved({"dominantFrequency": 4.0, "frequencyResolution": 1.0}))
        self.assertFalse(verdict.resolved(None))


if __name__ == "__main__":
    unittest.main(verbosity=2)

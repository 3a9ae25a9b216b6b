#!/usr/bin/python3
# Test of bin/plotBed end to end and of its readers: a synthetic 2-D bubbling-bed case in the
# solver's output format (tests/plot/syntheticCase.py) is plotted, fields are read ASCII and
# binary in grid order, and missing files/columns/keys fail with a message naming them.
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True             # no __pycache__ in the source tree
sys.path[:0] = [HERE, os.path.join(HERE, "..", "..", "bin")]

import syntheticCase as sc                 # noqa: E402
from plotting import common, fields, load, tables   # noqa: E402
from plotting.layout import as_grid        # noqa: E402

PLOTBED = os.path.join(sc.BIN, "plotBed")
PNGS = ("particles.png", "voidFraction.png", "pressureDrop.png", "energyFractions.png",
        "granularTemperature.png", "voidFractionHistograms.png", "bedHeight.png",
        "pressureSpectrum.png", "bubbles.png")
N = sc.NX * sc.NY


def run_plot(case, *options, env=None):
    return subprocess.run([PLOTBED, *options, case], capture_output=True, text=True,
                          timeout=300, env=env)


def index_field():
    """ix + 100 iy per cell in grid order: every cell's value names its place."""
    i = np.arange(N)
    return (i % sc.NX + 100 * (i // sc.NX)).astype(float)


class PlotBedTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="plotBedTest")
        cls.case = sc.make_case(os.path.join(cls.tmp.name, "bubblingBed"))
        cls.result = run_plot(cls.case)
        with open(os.path.join(cls.case, "postProcessing", "plotBed.json")) as f:
            cls.numbers = json.load(f)

    def test_verdict(self):
        # one bubble rising at every write time, none as wide as 2/3 of the column, at
        # u = 3 u_mf: bubbling; the verdict carries the summary's dp/W and cost as given
        v = self.numbers["verdict"]
        self.assertEqual(v["regime"], "bubbling")
        self.assertEqual(v["meanBubbleCount"], 1.0)
        self.assertAlmostEqual(v["pressureDropToWeightRatio"], 990.5 / sc.WEIGHT, delta=1e-12)
        self.assertIn("Verdict: bubbling (u = 3 u_mf", self.result.stderr)
        self.assertIn("cost 190 wall s per simulated s", self.result.stderr)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_writes_all_pictures(self):
        r = self.result
        self.assertEqual(r.returncode, 0, r.stderr)
        printed = [os.path.basename(line) for line in r.stdout.splitlines()]
        self.assertEqual(sorted(printed), sorted(PNGS + ("plotBed.json",)), r.stdout)
        for png in PNGS:
            path = os.path.join(self.case, "postProcessing", png)
            self.assertGreater(os.path.getsize(path), 5000, path)
        # the reader's .foam file, made and said so
        self.assertTrue(os.path.isfile(os.path.join(self.case, "case.foam")))
        self.assertIn("created case.foam", r.stderr)

    def test_pictures_show_the_bed(self):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.image as mpimg
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        for png in PNGS:
            img = mpimg.imread(os.path.join(self.case, "postProcessing", png))
            self.assertGreater(float(img[..., :3].std()), 0.05, png)
        img = mpimg.imread(os.path.join(self.case, "postProcessing", "particles.png"))
        rgb = img[..., :3]
        # particles coloured by speed: many strongly coloured pixels, not just black text
        chroma = rgb.max(axis=2) - rgb.min(axis=2)
        self.assertGreater(float((chroma > 0.3).mean()), 0.02)

    def test_numbers_of_the_synthetic_bed(self):
        sp = self.numbers["pressureSpectrum"]
        # the signal's 2.7 Hz sinusoid (15% of the weight, over 5% white noise) is the peak:
        # within one frequency bin (the Welch grid, 500 Hz / 2048 = 0.24 Hz)
        self.assertLessEqual(abs(sp["dominantFrequency"] - sc.PRESSURE_FREQUENCY),
                             sp["frequencyResolution"])
        self.assertIn("dominant pressure-drop frequency", self.result.stderr)
        b = self.numbers["bubbles"]
        # one disk of r = 2 cm (eps 0.97 > 0.8), the freeboard (eps 1) touching the top left out
        self.assertEqual([p["count"] for p in b["perTime"]], [1, 1])
        # it rises 0.04 m/s, 2 cell rows in 0.5 s: the same cells shifted, exact to rounding
        self.assertEqual(len(b["rises"]), 1)
        self.assertAlmostEqual(b["rises"][0]["riseVelocity"], 0.04, delta=1e-12)
        # bed to 0.15 m: rows below of eps 0.42 (0.64 where the bubble is), above 1: the
        # surface is the top edge of row 14, 0.15 m exactly (to rounding)
        self.assertTrue(np.allclose(self.numbers["bedHeight"]["surface"], sc.BED_H,
                                    atol=1e-12))

    # --- readers, through the modules ----------------------------------------------------------
    def test_field_reader_grid_order(self):
        hot = np.full(N, 0.4)
        hot[sc.NX - 1] = 0.99                  # grid order: row 0 (bottom), last column
        case = sc.fields_case(os.path.join(self.tmp.name, "order"),
                              {1.0: {"alpha": index_field(), "Theta": hot}})
        notes = []
        (t, d, f), = fields.read_fields(case, sc.SUMMARY, notes)
        self.assertEqual((t, d), (1.0, "1"))
        a = as_grid(sc.SUMMARY, f["alpha"])
        self.assertEqual(a[3, 7], 307)          # row = y index, column = x index
        self.assertTrue(np.array_equal(f["alpha"], index_field()))
        # the one hot cell lands at the bottom right, nowhere else: a transposed or
        # mirrored reading would put it in another corner
        th = as_grid(sc.SUMMARY, f["Theta"])
        self.assertEqual(np.unravel_index(np.argmax(th), th.shape), (0, sc.NX - 1))
        self.assertEqual(int((th > 0.5).sum()), 1)

    def test_ascii_and_binary_identical(self):
        rng = np.random.default_rng(7)
        times = {t: {"alpha": rng.uniform(0.35, 1, N), "Theta": rng.uniform(0, 1e-3, N),
                     "Us": rng.normal(0, 0.1, (N, 3))} for t in (0.5, 1.0)}
        ascii_case = sc.fields_case(os.path.join(self.tmp.name, "ascii"), times)
        binary_case = sc.to_binary(ascii_case, os.path.join(self.tmp.name, "binary"))
        with open(os.path.join(binary_case, "1", "alpha"), "rb") as f:
            self.assertIn(b"format      binary;", f.read(1000))
        a = fields.read_fields(ascii_case, sc.SUMMARY, [])
        b = fields.read_fields(binary_case, sc.SUMMARY, [])
        # foamFormatConvert writes the doubles it parsed: the same values bit for bit
        for (ta, _, fa), (tb, _, fb) in zip(a, b):
            self.assertEqual(ta, tb)
            for name in ("alpha", "Theta", "Us"):
                self.assertTrue(np.array_equal(fa[name], fb[name]), name)
        # and the ASCII reading is what was written (%.10g), in grid order, in VTK's single
        # precision: within one float32 rounding (2^-23 relative)
        expect = np.array(["%.10g" % v for v in times[1.0]["Us"].ravel()], dtype=float)
        self.assertTrue(np.allclose(a[1][2]["Us"].ravel(), expect, rtol=2.0 ** -23, atol=0))

    def test_field_reader_uniform_and_bad_grid(self):
        notes = []
        t = fields.read_fields(self.case, sc.SUMMARY, notes)
        self.assertEqual([x for x, _, _ in t], [0.5, 1.0])   # time 0 left out
        # 'uniform 1e-3', in VTK's single precision
        self.assertTrue(np.all(t[0][2]["Theta"] == np.float32(1e-3)))
        self.assertEqual(t[0][2]["Us"].shape, (N, 3))
        wrong = dict(sc.SUMMARY, gridCellsX=sc.NX + 1)
        with self.assertRaisesRegex(common.InputError, "800 cells"):
            fields.read_fields(self.case, wrong, notes)

    def test_table_columns_by_name_and_decimation(self):
        cols, header, _ = tables.read_table(
            os.path.join(self.case, "postProcessing", "energyBudget.dat"), "e",
            load.ENERGY_COLUMNS)
        self.assertIn("extraColumn", header)
        s = cols["fKin"] + cols["fRot"] + cols["fPot"] + cols["fDsp"] + cols["closureError"]
        self.assertTrue(np.allclose(s, 1.0, atol=1e-6))   # right columns, not positions
        t = np.arange(100000.0)
        y = np.sin(t / 50.0)
        y[54321] = 7.0
        td, yd = common.decimate(t, y)
        self.assertLessEqual(len(td), common.MAX_POINTS)
        self.assertEqual(yd.max(), 7.0)                  # peaks survive
        self.assertTrue(np.all(np.diff(td) > 0))

    def test_table_incomplete_last_row(self):
        path = os.path.join(self.tmp.name, "cut.dat")
        with open(path, "w") as f:
            f.write("# time a b\n0 1 2\n1 3 4\n2 5\n")
        cols, _, notes = tables.read_table(path, "cut.dat", ("time", "b"))
        self.assertEqual(list(cols["b"]), [2.0, 4.0])
        self.assertEqual(notes, ["cut.dat: ignored the incomplete last row"])

    # --- the animation -------------------------------------------------------------------------
    def test_animation_mp4_and_gif(self):
        case = os.path.join(self.tmp.name, "animated")
        shutil.copytree(self.case, case)
        r = run_plot(case, "--animation")
        self.assertEqual(r.returncode, 0, r.stderr)
        mp4 = os.path.join(case, "postProcessing", "particles.mp4")
        self.assertIn(mp4, r.stdout.splitlines())
        probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                "v:0", "-show_entries", "stream=nb_read_frames", "-of",
                                "csv=p=0", mp4], capture_output=True, text=True)
        self.assertEqual(probe.stdout.strip(), "3")      # one frame per snapshot file
        # without ffmpeg on PATH: a GIF of the same frames
        empty = os.path.join(self.tmp.name, "noPath")
        os.makedirs(empty, exist_ok=True)
        r = run_plot(case, "--animation", env=dict(os.environ, PATH=empty))
        self.assertEqual(r.returncode, 0, r.stderr)
        from PIL import Image
        with Image.open(os.path.join(case, "postProcessing", "particles.gif")) as gif:
            self.assertEqual(gif.n_frames, 3)

    # --- missing data --------------------------------------------------------------------------
    def check_fails(self, name, *words, **kw):
        case = sc.make_case(os.path.join(self.tmp.name, name), **kw)
        r = run_plot(case)
        self.assertNotEqual(r.returncode, 0, r.stdout)
        for w in words:
            self.assertIn(w, r.stderr)
        self.assertEqual(r.stdout, "")
        for png in PNGS:
            self.assertFalse(os.path.exists(os.path.join(case, "postProcessing", png)), png)
        return r

    def test_missing_energy_budget(self):
        self.check_fails("noEnergy", "energyBudget.dat", skip=("energyBudget.dat",))

    def test_missing_column(self):
        header = sc.ENERGY_HEADER.replace(" fDsp", "")
        self.check_fails("noFDsp", "energyBudget.dat", "'fDsp'", energy_header=header)

    def test_missing_key_dataset_and_field(self):
        r = self.check_fails("several", "'buoyantWeightPerArea'", "/velocity",
                             "missing file 1/alpha",
                             skip=("buoyantWeightPerArea", "velocity", "alpha1"))
        self.assertNotIn("0/alpha", r.stderr.replace("1/alpha", ""))   # time 0 ignored


if __name__ == "__main__":
    unittest.main(verbosity=2)

#!/usr/bin/python3
# Test of bin/plotBed: a small synthetic 2-D bubbling-bed case in the solver's output format
# is plotted (5 PNGs that show the bed), and missing files/columns/keys fail with a message
# naming them.  Plain python3 + unittest; exit status non-zero on failure.
import importlib.machinery
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PLOTBED = os.path.normpath(os.path.join(HERE, "..", "..", "bin", "plotBed"))
PNGS = ("particles.png", "voidFraction.png", "pressureDrop.png", "energyFractions.png",
        "granularTemperature.png", "voidFractionHistograms.png")

NX, NY = 20, 40
W, H = 0.1, 0.4
BED_H = 0.15
BUBBLE = (0.05, 0.08, 0.02)            # centre x, y and radius of a bubble [m]
WEIGHT = 986.0                        # buoyant weight per area [Pa]
ENERGY_HEADER = ("time Ekin Erot Epot Edsp EdspWall Edrag Ebuoy closureError "
                 "fKin fRot fPot fDsp extraColumn")   # one extra column in the middle


def load_module():
    sys.dont_write_bytecode = True    # no bin/__pycache__
    loader = importlib.machinery.SourceFileLoader("plotBed", PLOTBED)
    spec = importlib.util.spec_from_loader("plotBed", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


def foam_file(path, cls, location, obj, internal, fmt="ascii"):
    """An OpenFOAM field file as the solver writes it (ascii)."""
    patch_value = "uniform (0 0 0)" if cls == "volVectorField" else "uniform 0"
    with open(path, "w") as f:
        f.write(f"""/*--------------------------------*- C++ -*----------------------------------*\\
| =========                 |                                                 |
| \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox           |
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      {fmt};
    class       {cls};
    location    "{location}";
    object      {obj};
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

dimensions      [0 0 0 0 0 0 0];

internalField   {internal};

boundaryField
{{
    inlet
    {{
        type            zeroGradient;
    }}
    walls
    {{
        type            fixedValue;
        value           {patch_value};
    }}
    frontAndBack
    {{
        type            empty;
    }}
}}


// ************************************************************************* //
""")


def scalar_list(values):
    return ("nonuniform List<scalar> \n%d\n(\n" % len(values) +
            "\n".join("%.10g" % v for v in values) + "\n)\n")


def vector_list(values):
    return ("nonuniform List<vector> \n%d\n(\n" % len(values) +
            "\n".join("(%.10g %.10g %.10g)" % tuple(v) for v in values) + "\n)\n")


def cell_centres():
    xc = (np.arange(NX) + 0.5) * W / NX
    yc = (np.arange(NY) + 0.5) * H / NY
    X, Y = np.meshgrid(xc, yc)             # shape (NY, NX): x fastest when flattened
    return X.ravel(), Y.ravel()


def in_bubble(x, y, t):
    bx, by, br = BUBBLE
    return (x - bx) ** 2 + (y - (by + 0.04 * t)) ** 2 < br ** 2


def particles(t, rng):
    """Hexagonal packing of r = 2 mm disks in the lower part of the box, minus a bubble."""
    r = 0.002
    pts = []
    row = 0
    y = r
    while y < BED_H:
        x0 = r if row % 2 == 0 else 2 * r
        for x in np.arange(x0, W - r + 1e-12, 2 * r):
            if not in_bubble(x, y, t):
                pts.append((x, y, 0.0))
        row += 1
        y += r * np.sqrt(3.0)
    pos = np.array(pts)
    n = len(pos)
    d = np.hypot(pos[:, 0] - BUBBLE[0], pos[:, 1] - BUBBLE[1])
    speed = 0.05 + 0.5 * np.exp(-((d - BUBBLE[2]) / 0.01) ** 2)   # fast around the bubble
    ang = rng.uniform(0, 2 * np.pi, n)
    vel = np.column_stack([speed * np.cos(ang), speed * np.sin(ang), np.zeros(n)])
    return pos, vel, np.full(n, r)


def make_case(root, energy_header=ENERGY_HEADER, skip=()):
    rng = np.random.default_rng(1)
    pp = os.path.join(root, "postProcessing")
    os.makedirs(os.path.join(pp, "particles"))
    for d in ("constant", "system"):
        os.makedirs(os.path.join(root, d))

    summary = {"nParticles": 0, "gridCellsX": NX, "gridCellsY": NY,
               "domainMinX": 0.0, "domainMaxX": W, "domainMinY": 0.0, "domainMaxY": H,
               "pressureDropMean": 990.5, "pressureDropStd": 120.25,
               "buoyantWeightPerArea": WEIGHT, "simulatedTime": 1.0}
    for k in skip:
        summary.pop(k, None)

    # particle snapshots 0, 0.5, 1 s
    for i, t in enumerate((0.0, 0.5, 1.0)):
        pos, vel, rad = particles(t, rng)
        summary["nParticles"] = len(rad)
        with h5py.File(os.path.join(pp, "particles", "particles_%06d.h5" % i), "w") as f:
            f["position"] = pos
            if "velocity" not in skip:
                f["velocity"] = vel
            f["radius"] = rad
            f["id"] = np.arange(len(rad), dtype=np.int64)
            f.attrs["time"] = t
    with open(os.path.join(pp, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)

    # time directories: 0 (binary: must be ignored), 0.5 and 1 (ascii, one uniform field)
    x, y = cell_centres()
    os.makedirs(os.path.join(root, "0"))
    foam_file(os.path.join(root, "0", "alpha"), "volScalarField", "0", "alpha",
              "uniform 0.4", fmt="binary")
    for t, d in ((0.5, "0.5"), (1.0, "1")):
        os.makedirs(os.path.join(root, d, "uniform"))
        with open(os.path.join(root, d, "uniform", "time"), "w") as f:
            f.write("value %g;\n" % t)
        alpha = np.where(y < BED_H, 0.42, 1.0)
        alpha[in_bubble(x, y, t)] = 0.97
        foam_file(os.path.join(root, d, "alpha"), "volScalarField", d, "alpha",
                  scalar_list(alpha), fmt="binary" if "alphaBinary" in skip and d == "1"
                  else "ascii")
        us = np.column_stack([0.2 * np.sin(2 * np.pi * x / W) * (y < BED_H),
                              0.3 * np.cos(np.pi * x / W) * (y < BED_H), 0 * x])
        if t == 0.5:
            foam_file(os.path.join(root, d, "Theta"), "volScalarField", d, "Theta",
                      "uniform 1e-3")
            foam_file(os.path.join(root, d, "Us"), "volVectorField", d, "Us",
                      "uniform (0 0 0)")
        else:
            theta = np.where(y < BED_H, 1e-4 * (1 + 50 * in_bubble(x, y - 0.02, t)), 0.0)
            foam_file(os.path.join(root, d, "Theta"), "volScalarField", d, "Theta",
                      scalar_list(theta))
            foam_file(os.path.join(root, d, "Us"), "volVectorField", d, "Us",
                      vector_list(us))

    # bed pressure drop: 12000 steps of a bubbling signal around the weight
    n = 12000
    t = (np.arange(n) + 1) * 1e-4
    dp = WEIGHT * (1 + 0.15 * np.sin(2 * np.pi * 3 * t) + 0.05 * rng.standard_normal(n))
    mean = np.cumsum(dp) / np.arange(1, n + 1)
    std = np.sqrt(np.maximum(np.cumsum(dp ** 2) / np.arange(1, n + 1) - mean ** 2, 0))
    np.savetxt(os.path.join(pp, "bedPressureDrop.dat"), np.column_stack([t, dp, mean, std]),
               header="time pressureDrop runningMean runningStd", comments="# ", fmt="%.8g")

    # energy budget, columns found by name
    if "energyBudget.dat" not in skip:
        m = 2000
        te = np.linspace(0, 1, m)
        cols = energy_header.split()
        f_kin = 0.02 * (1 - np.exp(-te / 0.1))
        f_rot = 0.002 * (1 - np.exp(-te / 0.1))
        f_dsp = 0.3 * te
        closure = 1e-4 * np.sin(20 * te)
        f_pot = 1 - f_kin - f_rot - f_dsp - closure
        values = {"time": te, "fKin": f_kin, "fRot": f_rot, "fPot": f_pot, "fDsp": f_dsp,
                  "closureError": closure}
        table = np.column_stack([values.get(c, rng.uniform(0, 1, m)) for c in cols])
        np.savetxt(os.path.join(pp, "energyBudget.dat"), table, header=" ".join(cols),
                   comments="# ", fmt="%.8g")

    # void-fraction histograms of two probes (optional input: drawn when present)
    centres = (np.arange(50) + 0.5) / 50
    dense = np.exp(-0.5 * ((centres - 0.45) / 0.04) ** 2)
    bubble = np.exp(-0.5 * ((centres - 0.9) / 0.05) ** 2)
    mix = 0.7 * dense / dense.sum() + 0.3 * bubble / bubble.sum()
    np.savetxt(os.path.join(pp, "voidFractionHistograms.dat"),
               np.column_stack([centres, 50 * dense / dense.sum(), 50 * mix]),
               header="voidFraction probe0 probe1", comments="# ", fmt="%.8g")
    return root


def run_plot(case):
    return subprocess.run([PLOTBED, case], capture_output=True, text=True, timeout=120)


class PlotBedTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="plotBedTest")
        cls.case = make_case(os.path.join(cls.tmp.name, "bubblingBed"))
        cls.result = run_plot(cls.case)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_writes_all_pictures(self):
        r = self.result
        self.assertEqual(r.returncode, 0, r.stderr)
        printed = [os.path.basename(l) for l in r.stdout.splitlines()]
        self.assertEqual(sorted(printed), sorted(PNGS), r.stdout)
        for png in PNGS:
            path = os.path.join(self.case, "postProcessing", png)
            self.assertTrue(os.path.isfile(path), path)
            self.assertGreater(os.path.getsize(path), 5000, path)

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

    # --- readers, through the module ------------------------------------------------------
    def test_field_reader_order_and_forms(self):
        mod = load_module()
        d = os.path.join(self.tmp.name, "fields")
        os.makedirs(d, exist_ok=True)
        n = NX * NY
        ix, iy = np.arange(n) % NX, np.arange(n) // NX
        foam_file(os.path.join(d, "a"), "volScalarField", "1", "a", scalar_list(ix + 100 * iy))
        a = mod.read_foam_field(os.path.join(d, "a"), "a", "scalar", n).reshape(NY, NX)
        self.assertEqual(a[3, 7], 307)           # row = y index, column = x index
        foam_file(os.path.join(d, "u"), "volScalarField", "1", "u", "uniform 0.25")
        self.assertTrue(np.all(mod.read_foam_field(os.path.join(d, "u"), "u", "scalar", n)
                               == 0.25))
        v = np.column_stack([ix, iy, 0 * ix]).astype(float)
        foam_file(os.path.join(d, "v"), "volVectorField", "1", "v", vector_list(v))
        self.assertTrue(np.array_equal(
            mod.read_foam_field(os.path.join(d, "v"), "v", "vector", n), v))
        foam_file(os.path.join(d, "w"), "volVectorField", "1", "w", "uniform (1 2 0)")
        self.assertEqual(mod.read_foam_field(os.path.join(d, "w"), "w", "vector", n).shape,
                         (n, 3))
        foam_file(os.path.join(d, "c"), "volScalarField", "1", "c",
                  "nonuniform List<scalar> %d{0.5}" % n)
        self.assertTrue(np.all(mod.read_foam_field(os.path.join(d, "c"), "c", "scalar", n)
                               == 0.5))
        with self.assertRaisesRegex(mod.InputError, "799"):
            mod.read_foam_field(os.path.join(d, "a"), "a", "scalar", n - 1)
        foam_file(os.path.join(d, "b"), "volScalarField", "1", "b", "uniform 1", fmt="binary")
        with self.assertRaisesRegex(mod.InputError, "binary"):
            mod.read_foam_field(os.path.join(d, "b"), "b", "scalar", n)
        self.assertEqual([t for t, _ in mod.time_dirs(self.case)], [0.5, 1.0])

    def test_table_columns_by_name_and_decimation(self):
        mod = load_module()
        cols, header, _ = mod.read_table(
            os.path.join(self.case, "postProcessing", "energyBudget.dat"), "e",
            mod.ENERGY_COLUMNS)
        self.assertIn("extraColumn", header)
        s = cols["fKin"] + cols["fRot"] + cols["fPot"] + cols["fDsp"] + cols["closureError"]
        self.assertTrue(np.allclose(s, 1.0, atol=1e-6))   # right columns, not positions
        t = np.arange(100000.0)
        y = np.sin(t / 50.0)
        y[54321] = 7.0
        td, yd = mod.decimate(t, y)
        self.assertLessEqual(len(td), mod.MAX_POINTS)
        self.assertEqual(yd.max(), 7.0)                  # peaks survive
        self.assertTrue(np.all(np.diff(td) > 0))

    # --- missing data ----------------------------------------------------------------------
    def check_fails(self, name, *words, **kw):
        case = make_case(os.path.join(self.tmp.name, name), **kw)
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
        header = ENERGY_HEADER.replace(" fDsp", "")
        self.check_fails("noFDsp", "energyBudget.dat", "'fDsp'", energy_header=header)

    def test_missing_key_dataset_and_binary_field(self):
        r = self.check_fails("several", "'buoyantWeightPerArea'", "/velocity", "1/alpha",
                             "binary", skip=("buoyantWeightPerArea", "velocity",
                                             "alphaBinary"))
        self.assertNotIn("0/alpha", r.stderr.replace("1/alpha", ""))   # time 0 ignored


if __name__ == "__main__":
    unittest.main(verbosity=2)

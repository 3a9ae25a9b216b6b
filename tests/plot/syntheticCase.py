# Synthetic 2-D bubbling-bed cases in hardSphereFoam's output format, for the plotBed tests.
import json
import os
import shutil
import subprocess
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
BIN = os.path.join(ROOT, "bin")

NX, NY = 20, 40
W, H = 0.1, 0.4
BED_H = 0.15
BUBBLE = (0.05, 0.08, 0.02)            # centre x, y and radius of a bubble [m]
WEIGHT = 986.0                        # buoyant weight per area [Pa]
PRESSURE_FREQUENCY = 2.7              # Hz, of the synthetic pressure-drop signal
ENERGY_HEADER = ("time Ekin Erot Epot Edsp EdspWall Edrag Ebuoy closureError "
                 "fKin fRot fPot fDsp extraColumn")   # one extra column in the middle
SUMMARY = {"gridCellsX": NX, "gridCellsY": NY, "domainMinX": 0.0, "domainMaxX": W,
           "domainMinY": 0.0, "domainMaxY": H}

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
    outlet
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


CONTROL_DICT = """FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application hardSphereFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 1;
deltaT 1e-4; writeControl runTime; writeInterval 0.5; writeFormat ascii; writePrecision 17;
writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable no;
"""
BLOCK_MESH_DICT = """FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
vertices ((0 0 0) (%(W)g 0 0) (%(W)g %(H)g 0) (0 %(H)g 0)
          (0 0 0.01) (%(W)g 0 0.01) (%(W)g %(H)g 0.01) (0 %(H)g 0.01));
blocks (hex (0 1 2 3 4 5 6 7) (%(NX)d %(NY)d 1) simpleGrading (1 1 1));
boundary (outlet { type patch; faces ((3 7 6 2)); } inlet { type patch; faces ((0 1 5 4)); }
          walls { type wall; faces ((0 4 7 3) (1 2 6 5)); }
          frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); });
""" % {"W": W, "H": H, "NX": NX, "NY": NY}
_MESH = {}


def openfoam(cmd, case):
    """An OpenFOAM utility on a case, in bin/openfoamEnv's environment; its log on failure."""
    r = subprocess.run(["bash", "-c", f"source {BIN}/openfoamEnv >/dev/null 2>&1 && "
                        f"{cmd} -case {case}"], capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise RuntimeError(f"{cmd} failed:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")


def case_skeleton(root):
    """system/controlDict, system/blockMeshDict and constant/polyMesh of the 20 x 40 bed,
    one blockMesh run per test process, copied."""
    for d in ("constant", "system"):
        os.makedirs(os.path.join(root, d), exist_ok=True)
    with open(os.path.join(root, "system", "controlDict"), "w") as f:
        f.write(CONTROL_DICT)
    with open(os.path.join(root, "system", "blockMeshDict"), "w") as f:
        f.write(BLOCK_MESH_DICT)
    if "dir" not in _MESH:
        _MESH["tmp"] = tempfile.TemporaryDirectory(prefix="plotBedMesh")
        mesh_case = os.path.join(_MESH["tmp"].name, "mesh")
        shutil.copytree(os.path.join(root, "system"), os.path.join(mesh_case, "system"))
        os.makedirs(os.path.join(mesh_case, "constant"))
        openfoam("blockMesh", mesh_case)
        _MESH["dir"] = os.path.join(mesh_case, "constant", "polyMesh")
    shutil.copytree(_MESH["dir"], os.path.join(root, "constant", "polyMesh"))


def write_time(root, t, fields):
    """Time directory t with ASCII fields {name: scalar array (cells) or vector (cells, 3)}."""
    d = "%g" % t
    os.makedirs(os.path.join(root, d, "uniform"), exist_ok=True)
    with open(os.path.join(root, d, "uniform", "time"), "w") as f:
        f.write("value %g;\n" % t)
    for name, v in fields.items():
        v = np.asarray(v, dtype=float)
        cls, text = (("volVectorField", vector_list(v)) if v.ndim == 2 else
                     ("volScalarField", scalar_list(v)))
        foam_file(os.path.join(root, d, name), cls, d, name, text)


def fields_case(root, times):
    """A case of only mesh, summary grid and the fields {t: {name: array}}."""
    case_skeleton(root)
    os.makedirs(os.path.join(root, "postProcessing"))
    with open(os.path.join(root, "postProcessing", "summary.json"), "w") as f:
        json.dump(SUMMARY, f)
    for t, fields in times.items():
        write_time(root, t, fields)
    return root


def to_binary(src, dst):
    """A copy of case src with every field and the mesh rewritten binary by OpenFOAM's
    foamFormatConvert (writeFormat binary in its controlDict)."""
    shutil.copytree(src, dst)
    path = os.path.join(dst, "system", "controlDict")
    with open(path) as f:
        text = f.read().replace("writeFormat ascii;", "writeFormat binary;")
    with open(path, "w") as f:
        f.write(text)
    openfoam("foamFormatConvert", dst)
    return dst


def pressure_signal(rng, n=10000, dt=2e-3):
    """20 s of a bubbling pressure drop: the weight, a PRESSURE_FREQUENCY sinusoid of 15%,
    white noise of 5%."""
    t = (np.arange(n) + 1) * dt
    dp = WEIGHT * (1 + 0.15 * np.sin(2 * np.pi * PRESSURE_FREQUENCY * t) +
                   0.05 * rng.standard_normal(n))
    return t, dp


def write_particles(pp, summary, rng, skip):
    """Particle snapshots at 0, 0.5, 1 s."""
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


def write_bed_fields(root, skip):
    """Time directories: 0 (binary, uniform: ignored, as plotBed skips time 0), 0.5 and 1
    (a bed to BED_H, the bubble rising 0.04 m/s)."""
    x, y = cell_centres()
    os.makedirs(os.path.join(root, "0"))
    foam_file(os.path.join(root, "0", "alpha"), "volScalarField", "0", "alpha",
              "uniform 0.4", fmt="binary")
    for t in (0.5, 1.0):
        alpha = np.where(y < BED_H, 0.42, 1.0)
        alpha[in_bubble(x, y, t)] = 0.97
        us = np.column_stack([0.2 * np.sin(2 * np.pi * x / W) * (y < BED_H),
                              0.3 * np.cos(np.pi * x / W) * (y < BED_H), 0 * x])
        theta = np.where(y < BED_H, 1e-4 * (1 + 50 * in_bubble(x, y - 0.02, t)), 0.0)
        fields = {"alpha": alpha, "Theta": theta, "Us": us}
        if "alpha1" in skip and t == 1.0:
            del fields["alpha"]
        write_time(root, t, fields)
    d = os.path.join(root, "0.5")          # the uniform forms of the solver's first writes
    foam_file(os.path.join(d, "Theta"), "volScalarField", "0.5", "Theta", "uniform 1e-3")
    foam_file(os.path.join(d, "Us"), "volVectorField", "0.5", "Us", "uniform (0 0 0)")


def write_tables(pp, rng, energy_header, skip):
    """bedPressureDrop.dat, energyBudget.dat (columns by name), voidFractionHistograms.dat,
    flowStructure.dat."""
    t, dp = pressure_signal(rng)
    n = len(t)
    mean = np.cumsum(dp) / np.arange(1, n + 1)
    std = np.sqrt(np.maximum(np.cumsum(dp ** 2) / np.arange(1, n + 1) - mean ** 2, 0))
    np.savetxt(os.path.join(pp, "bedPressureDrop.dat"), np.column_stack([t, dp, mean, std]),
               header="time pressureDrop runningMean runningStd", comments="# ", fmt="%.8g")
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
    centres = (np.arange(50) + 0.5) / 50
    dense = np.exp(-0.5 * ((centres - 0.45) / 0.04) ** 2)
    bubble = np.exp(-0.5 * ((centres - 0.9) / 0.05) ** 2)
    mix = 0.7 * dense / dense.sum() + 0.3 * bubble / bubble.sum()
    np.savetxt(os.path.join(pp, "voidFractionHistograms.dat"),
               np.column_stack([centres, 50 * dense / dense.sum(), 50 * mix]),
               header="voidFraction probe0 probe1", comments="# ", fmt="%.8g")
    tf = np.linspace(0, 1, 201)
    np.savetxt(os.path.join(pp, "flowStructure.dat"),
               np.column_stack([tf, 1e-4 + 0 * tf, 0.07 + 0.005 * np.sin(8 * tf)]),
               header="time theta massCentre", comments="# ", fmt="%.8g")


def make_case(root, energy_header=ENERGY_HEADER, skip=()):
    """The whole synthetic case; skip names what to leave out (a summary key, 'velocity',
    'energyBudget.dat', 'alpha1': the field 1/alpha)."""
    rng = np.random.default_rng(1)
    pp = os.path.join(root, "postProcessing")
    os.makedirs(os.path.join(pp, "particles"))
    case_skeleton(root)
    summary = dict(SUMMARY, nParticles=0, pressureDropMean=990.5, pressureDropStd=120.25,
                   buoyantWeightPerArea=WEIGHT, simulatedTime=1.0, superficialVelocity=0.9,
                   uMf=0.3, pressureDropToWeightRatio=990.5 / WEIGHT, bedMassCentre=0.07,
                   wallSecondsPerSimulatedSecond=190.0, statisticsStartTime=0.0)
    for k in skip:
        summary.pop(k, None)
    write_particles(pp, summary, rng, skip)
    with open(os.path.join(pp, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    write_bed_fields(root, skip)
    write_tables(pp, rng, energy_header, skip)
    return root

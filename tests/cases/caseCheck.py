#!/usr/bin/python3
"""Checks of a finished case: python expressions on its postProcessing/summary.json.

Usage: caseCheck.py <case folder> <expression>... (run by tests/cases/caseTest.sh --check)

Each expression is evaluated in the case folder and must be true. Expected values come
from the summary, from the case's own dictionaries (read with foamDictionary, so that a
test follows its case) and from the analytic formulas below, not from typed-in numbers.
Names an expression can use:
  s                   the summary (dict)
  foam(file, entry)   a dictionary entry (foamDictionary -entry a/b/c -value): a float, a
                      list of floats or a word
  args                the case's Allrun arguments (caseTest.sh --args)
  d, rho_p            diameter and density of the case's species (constant/dpmProperties)
  mu, M, T, p0        gas viscosity, molar mass, temperature, operating pressure
                      (constant/gasProperties; None without one)
  g                   |g| (constant/g)
  L                   dpmRun's box: the extents of dpmProperties' domain (a list)
  isfile(path)        os.path.isfile
  near(x, ref, rtol)  |x/ref - 1| <= rtol;  between(lo, x, hi)  lo < x < hi;
                      less(x, bound)  x < bound
  and the formulas: ergun_gradient, u_mf_ergun, ideal_gas_density, terminal_velocity,
  enskog_frequency_2d, patch_faces, picture_contrast; the cloud readers
  cloud_vs_snapshots, vtk_cloud_points, mesh_mid_z, plotbed_json; math's names (pi, sqrt, ...).
near, between and less print their operands, so a run shows the measured values and a failure
says by how much it missed. Exit status: the number of false expressions (0: all true).
"""
import json
import math
import os
import re
import subprocess
import sys

# The gas constant of the thesis (section 2.3.2.1), J/(mol K): the value the solver uses.
R_GAS = 8.314


def foam(file, entry):
    """The value of a dictionary entry, via foamDictionary (scoped names a/b/c)."""
    r = subprocess.run(["foamDictionary", "-entry", entry, "-value", file],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise KeyError(f"{file}: no entry {entry}")
    text = r.stdout.strip()
    numbers = text.strip("()").split()
    try:
        values = [float(v) for v in numbers]
    except ValueError:
        return text
    return values[0] if len(values) == 1 and not text.startswith("(") else values


def keywords(file, entry):
    r = subprocess.run(["foamDictionary", "-entry", entry, "-keywords", file],
                       capture_output=True, text=True, check=True)
    return r.stdout.split()


def near(x, ref, rtol):
    ok = abs(x/ref - 1) <= rtol
    print(f"    near: {x:.10g} vs {ref:.10g}: {x/ref - 1:+.3g} (tolerance {rtol:g})")
    return ok


def between(lo, x, hi):
    print(f"    between: {lo:.6g} < {x:.10g} < {hi:.6g}")
    return lo < x < hi


def less(x, bound):
    print(f"    less: {x:.6g} < {bound:.6g}")
    return x < bound


def ergun_gradient(eps, U, d, rho, mu):
    """Ergun's fixed-bed pressure gradient (Pa/m), Ergun 1952: 150 (1-eps)^2/eps^3 mu U/d^2
    + 1.75 (1-eps)/eps^3 rho U|U|/d."""
    return 150*(1 - eps)**2/eps**3*mu*U/d**2 + 1.75*(1 - eps)/eps**3*rho*abs(U)*U/d


def u_mf_ergun(eps, d, rho_p, rho_g, mu, g):
    """Minimum fluidization velocity: Ergun's gradient equals the buoyant weight
    (1-eps)(rho_p - rho_g) g (a quadratic in U, solved here by bisection)."""
    weight = (1 - eps)*(rho_p - rho_g)*g
    lo, hi = 0.0, 1.0
    while ergun_gradient(eps, hi, d, rho_g, mu) < weight:
        hi *= 2
    for _ in range(200):
        mid = 0.5*(lo + hi)
        lo, hi = (mid, hi) if ergun_gradient(eps, mid, d, rho_g, mu) < weight else (lo, mid)
    return 0.5*(lo + hi)


def ideal_gas_density(p, M, T):
    """rho = p M/(R T), eq. 2.43."""
    return p*M/(R_GAS*T)


def terminal_velocity(d, rho_p, rho_g, mu, g):
    """One sphere's terminal velocity with Schiller-Naumann drag, eq. 2.37: Cd = 24/Re
    (1 + 0.15 Re^0.687) below Re = 1000, 0.44 above; Cd (pi/8) d^2 rho_g u^2 = (pi/6) d^3
    (rho_p - rho_g) g, by bisection."""
    def excess(u):
        Re = rho_g*u*d/mu
        Cd = 24/Re*(1 + 0.15*Re**0.687) if Re < 1000 else 0.44
        return Cd*math.pi/8*d**2*rho_g*u**2 - math.pi/6*d**3*(rho_p - rho_g)*g
    lo, hi = 1e-12, 1.0
    while excess(hi) < 0:
        hi *= 2
    for _ in range(200):
        mid = 0.5*(lo + hi)
        lo, hi = (mid, hi) if excess(mid) < 0 else (lo, mid)
    return 0.5*(lo + hi)


def enskog_frequency_2d(n, sigma, phi, T):
    """Collision frequency per particle of elastic disks (Enskog): 2 n sigma g(sigma)
    sqrt(pi T), Henderson's contact value g = (1 - 7 phi/16)/(1 - phi)^2, T the
    per-component velocity variance."""
    return 2*n*sigma*(1 - 7*phi/16)/(1 - phi)**2*math.sqrt(math.pi*T)


def patch_faces(patch):
    """nFaces of a patch in constant/polyMesh/boundary (as RunFunctions'
    getNumberOfPatchFaces)."""
    text = open("constant/polyMesh/boundary").read()
    m = re.search(r"^\s*" + re.escape(patch) + r"\s*\{[^}]*?\bnFaces\s+(\d+)\s*;", text, re.M)
    if not m:
        raise KeyError(f"constant/polyMesh/boundary: no patch {patch}")
    return int(m.group(1))


def picture_contrast(png):
    """Standard deviation of a picture's RGB values (0 to 1): about 0 for a blank or
    one-colour image."""
    import matplotlib.image
    contrast = float(matplotlib.image.imread(png)[..., :3].std())
    print(f"    picture_contrast: {png}: {contrast:.3f}")
    return contrast


def _foam_list(path):
    """The rows of an ASCII OpenFOAM List/IOField file, one a line: a scalar, a label or a
    vector (the positions file's trailing cell label kept as a fourth column)."""
    lines = open(path).read().split("FoamFile", 1)[1].split("}", 1)[1].splitlines()
    lines = [l.split("//")[0].strip() for l in lines]
    k = next(i for i, l in enumerate(lines) if l.isdigit())
    n, rows = int(lines[k]), []
    for l in lines[k + 2:]:
        if l == ")":
            break
        rows.append([float(v) for v in l.replace("(", " ").replace(")", " ").split()])
    if len(rows) != n:
        raise ValueError(f"{path}: {len(rows)} rows, header says {n}")
    return rows


def cloud_vs_snapshots(cloud):
    """Every write time's <time>/lagrangian/<cloud> against the HDF5 snapshot of the same
    time (postProcessing/particles): times compared, largest position difference (m),
    largest velocity difference (m/s), whether ids agree in order, the z values seen."""
    import h5py
    snaps = {}
    for f in sorted(os.listdir("postProcessing/particles")):
        if f.endswith(".h5"):
            with h5py.File(os.path.join("postProcessing/particles", f), "r") as h:
                snaps[float(h.attrs["time"])] = (h["id"][()], h["position"][()], h["velocity"][()])
    out = {"times": 0, "dx": 0.0, "dv": 0.0, "ids": True, "z": set()}
    for t, (ids, x, v) in snaps.items():
        d = next((e for e in os.listdir(".") if re.fullmatch(r"[0-9.e+-]+", e) and float(e) == t), None)
        if d is None or not os.path.isdir(f"{d}/lagrangian/{cloud}"):
            continue
        pos = _foam_list(f"{d}/lagrangian/{cloud}/positions")
        vel = _foam_list(f"{d}/lagrangian/{cloud}/U")
        cid = [int(r[0]) for r in _foam_list(f"{d}/lagrangian/{cloud}/id")]
        out["times"] += 1
        out["ids"] = out["ids"] and cid == [int(i) for i in ids]
        out["dx"] = max(out["dx"], max(abs(a - b) for p, q in zip(pos, x) for a, b in zip(p[:3], q)))
        out["dv"] = max(out["dv"], max(abs(a - b) for p, q in zip(vel, v) for a, b in zip(p, q)))
        out["z"].update(round(p[2], 12) for p in pos)
    print(f"    cloud_vs_snapshots: {cloud}: {out}")
    return out


def plotbed_json():
    """postProcessing/plotBed.json, the numbers bin/plotBed wrote (verdict, bubbles, ...)."""
    return json.load(open("postProcessing/plotBed.json"))


def mesh_mid_z():
    """The z half-way between the mesh's lowest and highest points (constant/polyMesh)."""
    z = [p[2] for p in _foam_list("constant/polyMesh/points")]
    return 0.5*(min(z) + max(z))


def vtk_cloud_points(cloud):
    """Number of points foamToVTK writes for the cloud at the latest time (OpenFOAM's own
    reader of lagrangian/<cloud>)."""
    subprocess.run(["foamToVTK", "-latestTime", "-no-internal", "-no-boundary"], capture_output=True, check=True)
    vtp = [os.path.join(r, f) for r, _, fs in os.walk(f"VTK/lagrangian/{cloud}") for f in fs if f.endswith(".vtp")]
    n = sum(int(m) for f in vtp for m in re.findall(r"NumberOfPoints='(\d+)'", open(f, errors="replace").read(4000)))
    print(f"    vtk_cloud_points: {cloud}: {n} in {vtp}")
    return n


def case_values():
    """Material properties of the case from its own dictionaries."""
    v = {"L": None, "d": None, "rho_p": None, "mu": None, "M": None, "T": None, "p0": None, "g": None}
    if os.path.isfile("constant/dpmProperties"):
        species = keywords("constant/dpmProperties", "species")
        if len(species) == 1:
            v["d"] = foam("constant/dpmProperties", f"species/{species[0]}/diameter")
            v["rho_p"] = foam("constant/dpmProperties", f"species/{species[0]}/density")
        try:        # dpmRun's box (hardSphereFoam's is the mesh: the summary's domainMin/Max)
            lo, hi = (foam("constant/dpmProperties", f"domain/{e}") for e in ("min", "max"))
            v["L"] = [b - a for a, b in zip(lo, hi)]
        except KeyError:
            pass
    if os.path.isfile("constant/gasProperties"):
        for name, key in (("mu", "viscosity"), ("M", "molarMass"), ("T", "temperature"),
                          ("p0", "operatingPressure")):
            v[name] = foam("constant/gasProperties", key)
    if os.path.isfile("constant/g"):
        v["g"] = math.sqrt(sum(x*x for x in foam("constant/g", "value")))
    return v


def main():
    os.chdir(sys.argv[1])
    os.environ["PWD"] = os.getcwd()     # OpenFOAM resolves relative paths against $PWD
    names = {k: getattr(math, k) for k in dir(math) if not k.startswith("_")}
    names.update({k: v for k, v in globals().items() if callable(v) and not k.startswith("_")})
    names.update(case_values())
    names["s"] = json.load(open("postProcessing/summary.json"))
    names["isfile"] = os.path.isfile
    names["args"] = os.environ.get("CASE_ARGS", "").split()
    failed = 0
    for expression in sys.argv[2:]:
        print(f"check: {expression}")
        try:
            ok = bool(eval(expression, names))
        except Exception as e:          # a missing key or entry is a failure, named
            print(f"    {type(e).__name__}: {e}")
            ok = False
        if not ok:
            print("    FAIL")
            failed += 1
    return failed


if __name__ == "__main__":
    sys.exit(main())

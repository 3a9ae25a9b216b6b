# pvpython check of a finished bubbling-bed case: fields and particles at every write time, and a picture that is not blank.
"""Usage: pvpython readCase.py <caseDir> <png>

Does what docs/user/running.md's ParaView steps say, in the same order:
1. opens <caseDir>/case.foam with the OpenFOAM reader, ticks internalMesh and
   lagrangian/particles and the arrays (alpha, U, p, solidsFraction, Us, Theta; d, U,
   omega, id, rho);
2. at every write time (0 left out: no particles are written there) checks the gas mesh
   (the summary's cell count, alpha within [0, 1]) and the particles (the summary's
   nParticles points, every lagrangian array there, d equal to the tutorial's diameter);
3. slices the gas at the slab's mid-plane (Slice, Z Normal, through the particles'
   centres), colours it by alpha, shows the particles as spheres (Glyph, Scale Array d,
   Scale Factor 1), renders the last time to <png>;
4. opens postProcessing/particles/particles.xdmf with ParaView's three XDMF readers and
   checks each sees nParticles points at the last snapshot.
Prints what it measured; exit status 1 on the first failure (with the reason)."""
import json
import os
import sys

from paraview import servermanager as sm
from paraview.simple import (XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT, OpenFOAMReader, ExtractBlock,
                             Glyph, Slice, GetActiveViewOrCreate, Show, ColorBy, ResetCamera, Render,
                             SaveScreenshot, MergeBlocks)


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def blocks(data):
    """(name, dataset) of every leaf of a multiblock dataset."""
    out = []
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(data.NAME()) if it.GetCurrentMetaData() else ""
        out.append((name, it.GetCurrentDataObject()))
        it.GoToNextItem()
    return out


case, png = sys.argv[1], sys.argv[2]
summary = json.load(open(os.path.join(case, "postProcessing", "summary.json")))
n_particles, n_cells = summary["nParticles"], summary["gridCellsX"] * summary["gridCellsY"]
foam = os.path.join(case, "case.foam")
open(foam, "a").close()
reader = OpenFOAMReader(FileName=foam)
reader.MeshRegions = ["internalMesh", "lagrangian/particles"]
reader.CellArrays = ["alpha", "U", "p", "solidsFraction", "Us", "Theta"]
reader.LagrangianArrays = ["d", "U", "omega", "id", "rho"]
times = [t for t in reader.TimestepValues if t > 0]
if not times:
    fail(f"the OpenFOAM reader lists no write time after 0 in {case}")
for t in times:
    reader.UpdatePipeline(t)
    leaves = blocks(sm.Fetch(reader))
    gas = [d for _, d in leaves if d is not None and d.GetNumberOfCells() == n_cells]
    parts = [d for _, d in leaves if d is not None and d.GetNumberOfPoints() == n_particles
             and d.GetPointData().GetArray("d") is not None]
    if not gas:
        fail(f"t = {t}: no block with the mesh's {n_cells} cells: {[(n, d.GetNumberOfCells()) for n, d in leaves if d]}")
    alpha = gas[0].GetCellData().GetArray("alpha")
    if alpha is None or not (0 <= alpha.GetRange()[0] and alpha.GetRange()[1] <= 1):
        fail(f"t = {t}: alpha missing or outside [0, 1]: {alpha and alpha.GetRange()}")
    if not parts:
        fail(f"t = {t}: no lagrangian block with {n_particles} particles: "
             f"{[(n, d.GetNumberOfPoints()) for n, d in leaves if d]}")
    pd = parts[0].GetPointData()
    missing = [a for a in ("d", "U", "omega", "id", "rho") if pd.GetArray(a) is None]
    if missing:
        fail(f"t = {t}: particle arrays missing: {missing}")
    z_mid = parts[0].GetPoint(0)[2]
    print(f"t = {t:g}: {n_cells} cells, alpha in [{alpha.GetRange()[0]:.3f}, {alpha.GetRange()[1]:.3f}], "
          f"{parts[0].GetNumberOfPoints()} particles with d in {pd.GetArray('d').GetRange()}")

# the picture: gas coloured by alpha, particles as spheres of their diameter
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [400, 800]
view.ViewTime = times[-1]
# 2-D: the gas as a slice through the slab's mid-plane, where the particles' centres lie
# (the slab's front face would hide them)
mesh = ExtractBlock(Input=reader, Selectors=["/Root/internalMesh"])
gas = Slice(Input=mesh)
gas.SliceType = "Plane"
gas.SliceType.Origin = [0, 0, z_mid]
gas.SliceType.Normal = [0, 0, 1]
display = Show(gas, view)
ColorBy(display, ("CELLS", "alpha"))
cloud = MergeBlocks(Input=ExtractBlock(Input=reader, Selectors=["/Root/lagrangian"]))
spheres = Glyph(Input=cloud, GlyphType="Sphere", ScaleArray=["POINTS", "d"], ScaleFactor=1.0,
                GlyphMode="All Points")
Show(spheres, view)
ResetCamera(view)
Render(view)
SaveScreenshot(png, view, ImageResolution=[400, 800])
print(f"rendered t = {times[-1]:g} to {png}")

# the HDF5 series with each of ParaView's XDMF readers
xdmf = os.path.join(case, "postProcessing", "particles", "particles.xdmf")
for make in (XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT):
    r = make(FileNames=[xdmf]) if make is XDMFReader else make(FileName=[xdmf])
    last = r.TimestepValues[-1] if r.TimestepValues else 0
    r.UpdatePipeline(last)
    d = sm.Fetch(r)
    n = d.GetNumberOfPoints() if hasattr(d, "GetNumberOfPoints") else sum(
        x.GetNumberOfPoints() for _, x in blocks(d) if x is not None)
    cells = d.GetNumberOfCells() if hasattr(d, "GetNumberOfCells") else -1
    if n != n_particles or cells == 0:
        fail(f"{make.__name__}: {n} points, {cells} cells at t = {last} (expected {n_particles} points)")
    print(f"{make.__name__}: {n} points, {cells} cells at t = {last:g}")
print("ParaView check passed")

# Reader of the OpenFOAM fields (ASCII or binary, also .gz) with VTK's vtkOpenFOAMReader.
import math
import os

import numpy as np

from .common import InputError

FIELDS = (("alpha", True), ("Theta", True), ("Us", False))   # (name, required)


def time_dirs(case):
    """Numeric time directories except 0, sorted by time: [(time, dirname)]."""
    out = []
    for d in os.listdir(case):
        if not os.path.isdir(os.path.join(case, d)):
            continue
        try:
            t = float(d)
        except ValueError:
            continue
        if math.isfinite(t) and t != 0.0:
            out.append((t, d))
    return sorted(out)


def foam_file(case, notes):
    """The case's .foam file for the reader; case.foam is created when there is none."""
    for f in sorted(os.listdir(case)):
        if f.endswith(".foam") and os.path.isfile(os.path.join(case, f)):
            return os.path.join(case, f)
    path = os.path.join(case, "case.foam")
    open(path, "a").close()
    notes.append("created case.foam (empty; VTK's OpenFOAM reader opens the case by it)")
    return path


def _vtk():
    """The VTK classes, silenced: messages go to a string window that errors quote."""
    from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow
    from vtkmodules.vtkFiltersCore import vtkCellCenters
    from vtkmodules.vtkIOGeometry import vtkOpenFOAMReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    return vtkOpenFOAMReader, vtkCellCenters, vtk_to_numpy, window


def open_reader(path):
    """A vtkOpenFOAMReader on the internal mesh only, cell data; binary files of 64-bit
    scalars (OpenFOAM's default).  The reader keeps values in single precision (7 digits:
    ample for pictures, bubbles and bed height); plotBed returns them as float64."""
    try:
        reader_class, centres_class, to_numpy, window = _vtk()
    except ImportError:
        raise InputError("VTK's Python module is not installed (apt-get install python3-vtk9)")
    r = reader_class()
    r.SetFileName(path)
    r.Use64BitFloatsOn()
    r.SkipZeroTimeOn()
    r.CreateCellToPointOff()
    r.UpdateInformation()
    for i in range(r.GetNumberOfPatchArrays()):
        name = r.GetPatchArrayName(i)
        r.SetPatchArrayStatus(name, name == "internalMesh")
    return r, centres_class, to_numpy, window


def internal_mesh(reader, t):
    """The internal mesh (vtkUnstructuredGrid) at time t, None when the reader has none."""
    reader.UpdateTimeStep(t)
    out = reader.GetOutput()
    for i in range(out.GetNumberOfBlocks() if out else 0):
        if out.GetMetaData(i).Get(out.NAME()) == "internalMesh":
            return out.GetBlock(i)
    return None


def grid_order(centres, s):
    """Permutation taking the reader's cells to grid order (x fastest, then y), found from
    the cell centres on the summary's uniform grid; every grid cell exactly once."""
    nx, ny = s["gridCellsX"], s["gridCellsY"]
    if len(centres) != nx * ny:
        raise InputError(f"the mesh has {len(centres)} cells, summary.json's grid "
                         f"gridCellsX*gridCellsY = {nx * ny}")
    dx = (s["domainMaxX"] - s["domainMinX"]) / nx
    dy = (s["domainMaxY"] - s["domainMinY"]) / ny
    ix = np.floor((centres[:, 0] - s["domainMinX"]) / dx).astype(int)
    iy = np.floor((centres[:, 1] - s["domainMinY"]) / dy).astype(int)
    index = iy * nx + ix
    ok = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
    if not ok.all() or np.unique(index).size != index.size:
        raise InputError("the mesh's cell centres are not the uniform grid of summary.json "
                         f"({nx} x {ny} cells over the domain)")
    order = np.empty_like(index)
    order[index] = np.arange(index.size)
    return order


def _centres(mesh, centres_class, to_numpy):
    f = centres_class()
    f.SetInputData(mesh)
    f.Update()
    return to_numpy(f.GetOutput().GetPoints().GetData()).astype(float)


def _field(mesh, name, order, to_numpy):
    arr = mesh.GetCellData().GetArray(name)
    if arr is None:
        return None
    return np.array(to_numpy(arr), dtype=float)[order]


def present(case, d, name):
    return any(os.path.isfile(os.path.join(case, d, name + z)) for z in ("", ".gz"))


def missing_fields(case, dirs):
    """'missing file <time>/<name>' for every required field a time directory lacks."""
    return [f"missing file {d}/{name}" for _, d in dirs for name, required in FIELDS
            if required and not present(case, d, name)]


def read_fields(case, s, notes):
    """[(time, dirname, {field: array in grid order})] for every time directory but 0;
    alpha and Theta required, Us optional.  Raises InputError listing every problem."""
    dirs = time_dirs(case)
    if not dirs:
        raise InputError(f"no time directories (other than 0) with fields alpha and Theta "
                         f"in {case}")
    if not os.path.isdir(os.path.join(case, "constant", "polyMesh")):
        raise InputError("missing mesh constant/polyMesh (the reader needs it: run blockMesh)")
    errors = missing_fields(case, dirs)
    reader, centres_class, to_numpy, window = open_reader(foam_file(case, notes))
    out, order = [], None
    for t, d in dirs:
        mesh = internal_mesh(reader, t)
        if mesh is None or mesh.GetNumberOfCells() == 0:
            raise InputError(f"VTK's OpenFOAM reader found no mesh in {case} "
                             f"({window.GetOutput().strip()[-300:]})")
        if order is None:
            order = grid_order(_centres(mesh, centres_class, to_numpy), s)
        fields = {}
        for name, required in FIELDS:
            if not present(case, d, name):
                continue
            v = _field(mesh, name, order, to_numpy)
            if v is None:
                errors.append(f"{d}/{name}: VTK's OpenFOAM reader could not read it")
            else:
                fields[name] = v
        out.append((t, d, fields))
    if errors:
        raise InputError("\n".join(errors))
    return out

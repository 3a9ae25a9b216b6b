# Reader of the particle snapshots postProcessing/particles/particles_<n>.h5 (h5py).
import math
import os
import re

import numpy as np

from .common import InputError, choose, rel


def particle_files(pdir):
    """The snapshot files in file-number order."""
    out = []
    if os.path.isdir(pdir):
        for f in os.listdir(pdir):
            m = re.fullmatch(r"particles_(\d+)\.h5", f)
            if m:
                out.append((int(m.group(1)), os.path.join(pdir, f)))
    return [p for _, p in sorted(out)]


def import_h5py():
    try:
        import h5py
    except ImportError:
        raise InputError("python3-h5py is not installed (apt-get install python3-h5py)")
    return h5py


def read_particles(path, name, h5py):
    """{'time', 'position' (n, 2), 'speed' (n,), 'radius' (n,)} of one snapshot."""
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise InputError(f"{name}: not a readable HDF5 file ({e})")
    with f:
        missing = [d for d in ("position", "velocity", "radius") if d not in f]
        if missing:
            raise InputError(f"{name}: no dataset " + ", ".join("/" + d for d in missing))
        if "time" not in f.attrs:
            raise InputError(f"{name}: no root attribute 'time'")
        pos = np.asarray(f["position"][()], dtype=float)
        vel = np.asarray(f["velocity"][()], dtype=float)
        rad = np.asarray(f["radius"][()], dtype=float).reshape(-1)
        t = float(np.asarray(f.attrs["time"]).reshape(-1)[0])
    n = rad.size
    for dname, a in (("position", pos), ("velocity", vel)):
        if a.ndim != 2 or a.shape[0] != n or a.shape[1] < 2:
            raise InputError(f"{name}: /{dname} has shape {a.shape}, expected ({n}, 3) "
                             f"for the {n} radii")
    return {"time": t, "position": pos[:, :2], "speed": np.linalg.norm(vel, axis=1),
            "radius": rad}


def particle_time(path, h5py):
    try:
        with h5py.File(path, "r") as f:
            return float(np.asarray(f.attrs["time"]).reshape(-1)[0])
    except (OSError, KeyError):
        return None


def snapshot_files(case, t_from):
    """The snapshot files with time >= t_from (all without it), checked to exist."""
    files = particle_files(os.path.join(case, "postProcessing", "particles"))
    if not files:
        raise InputError("missing files postProcessing/particles/particles_000000.h5, ... "
                         "(no particles_<n>.h5 found)")
    if t_from is None:
        return files
    h5py = import_h5py()
    kept = [f for f in files if (particle_time(f, h5py) or -math.inf) >= t_from]
    if not kept:
        raise InputError(f"no particle file in postProcessing/particles has time >= {t_from}")
    return kept


def read_snapshots(case, files, nsnap, errors):
    """Up to nsnap snapshots spread over files; problems appended to errors."""
    h5py = import_h5py()
    snaps = []
    for i in choose(len(files), nsnap):
        try:
            snaps.append(read_particles(files[i], rel(case, files[i]), h5py))
        except InputError as e:
            errors.append(str(e))
    return snaps

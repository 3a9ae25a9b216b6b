# Readers of postProcessing/summary.json and the '# time col col ...' tables (numpy's genfromtxt).
import json
import math
import os
import warnings

import numpy as np

from .common import InputError

SUMMARY_KEYS = ("gridCellsX", "gridCellsY", "domainMinX", "domainMaxX", "domainMinY",
                "domainMaxY", "pressureDropMean", "pressureDropStd", "buoyantWeightPerArea")


def read_summary(path, name):
    """summary.json as a dict, every key plotBed needs checked (all problems at once)."""
    if not os.path.isfile(path):
        raise InputError(f"missing file {name}")
    try:
        with open(path) as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{name}: not readable JSON ({e})")
    if not isinstance(s, dict):
        raise InputError(f"{name}: expected a JSON object")
    problems = [p for key in SUMMARY_KEYS for p in _key_problems(s, key, name)]
    if not problems:
        problems = _grid_problems(s, name)
    if problems:
        raise InputError("\n".join(problems))
    s = dict(s)
    s["gridCellsX"], s["gridCellsY"] = int(s["gridCellsX"]), int(s["gridCellsY"])
    return s


def _key_problems(s, key, name):
    v = s.get(key)
    if v is None:
        return [f"{name}: missing key '{key}'"]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        return [f"{name}: key '{key}' is not a finite number ({v!r})"]
    return []


def _grid_problems(s, name):
    problems = []
    for key in ("gridCellsX", "gridCellsY"):
        if s[key] != int(s[key]) or s[key] < 1:
            problems.append(f"{name}: key '{key}' must be a positive integer ({s[key]!r})")
    for a in ("X", "Y"):
        if not s["domainMax" + a] > s["domainMin" + a]:
            problems.append(f"{name}: domainMax{a} must exceed domainMin{a}")
    return problems


def header_names(path, name):
    """The column names of the first line, '# time col col ...'."""
    with open(path) as f:
        for line in f:
            if line.strip():
                if line.lstrip().startswith("#"):
                    return line.lstrip().lstrip("#").split()
                break
    raise InputError(f"{name}: no header line '# time ...' before the data")


def read_table(path, name, needed, optional=()):
    """Whitespace table with a '# name name ...' header: ({column: array}, header, notes)
    for the needed columns and those optional ones the header has; rows without the
    header's number of columns (a run stopped mid-line) are left out and noted."""
    if not os.path.isfile(path):
        raise InputError(f"missing file {name}")
    header = header_names(path, name)
    missing = [c for c in needed if c not in header]
    if missing:
        raise InputError(f"{name}: header has no column " +
                         ", ".join(f"'{c}'" for c in missing) +
                         f" (header: '# {' '.join(header)}')")
    cols = list(needed) + [c for c in optional if c in header and c not in needed]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")       # rows of another length: counted below
        data = np.genfromtxt(path, comments="#", names=header, deletechars="",
                             invalid_raise=False, ndmin=1)
    rows = _data_rows(path)
    notes = _row_notes(name, rows, data.size, len(header))
    return {c: np.asarray(data[c], dtype=float) for c in cols}, header, notes


def _data_rows(path):
    with open(path) as f:
        return [line.split() for line in f if line.strip() and not line.lstrip().startswith("#")]


def _row_notes(name, rows, kept, ncol):
    if not rows or not kept:
        raise InputError(f"{name}: no data rows with the {ncol} columns of the header")
    bad = len(rows) - kept
    if bad == 0:
        return []
    if bad == 1 and len(rows[-1]) != ncol:
        return [f"{name}: ignored the incomplete last row"]
    return [f"{name}: ignored {bad} rows without {ncol} columns"]

# Loads everything plotBed draws from a case, checking it all before anything is drawn.
import os

from .common import InputError
from .fields import missing_fields, read_fields, time_dirs
from .particles import read_snapshots, snapshot_files
from .tables import read_summary, read_table

PRESSURE_COLUMNS = ("time", "pressureDrop", "runningMean")
ENERGY_COLUMNS = ("time", "fKin", "fRot", "fPot", "fDsp", "closureError")
FLOW_COLUMNS = ("time", "massCentre")


class Loader:
    """Collects the case's data; every problem goes to errors, remarks to notes."""

    def __init__(self, case):
        self.case = case
        self.pp = os.path.join(case, "postProcessing")
        self.errors, self.notes = [], []

    def attempt(self, fn, *a):
        try:
            return fn(*a)
        except InputError as e:
            self.errors.extend(str(e).split("\n"))
            return None

    def table(self, fname, needed, optional=(), required=True):
        """Columns of postProcessing/<fname>, None when missing (an error if required)."""
        path = os.path.join(self.pp, fname)
        if not required and not os.path.isfile(path):
            return None
        r = self.attempt(read_table, path, "postProcessing/" + fname, needed, optional)
        if r is None:
            return None
        self.notes += r[2]
        return r[0]


def load_case(case, nsnap, t_from):
    """({summary, pressure, energy, histograms?, flow?, times, particles, particleFiles},
    errors, notes)."""
    ld = Loader(case)
    data = {"summary": ld.attempt(read_summary, os.path.join(ld.pp, "summary.json"),
                                  "postProcessing/summary.json")}
    data["pressure"] = ld.table("bedPressureDrop.dat", PRESSURE_COLUMNS, ("runningStd",))
    data["energy"] = ld.table("energyBudget.dat", ENERGY_COLUMNS)
    # optional: only runs with void-fraction probes / flowStructure yes write them
    data["histograms"] = ld.table("voidFractionHistograms.dat", ("voidFraction",),
                                  tuple(f"probe{k}" for k in range(1000)), required=False)
    data["flow"] = ld.table("flowStructure.dat", FLOW_COLUMNS, required=False)
    s = data["summary"]
    if s is not None:
        data["times"] = ld.attempt(read_fields, case, s, ld.notes) or []
    else:
        data["times"] = []     # their grid comes from summary.json: only checked to exist
        ld.errors += missing_fields(case, time_dirs(case))
    _note_missing_us(data["times"], ld.notes)
    files = ld.attempt(snapshot_files, case, t_from) or []
    data["particleFiles"] = files
    data["particles"] = (ld.attempt(read_snapshots, case, files, nsnap, ld.errors) or []
                         if files else [])
    return data, ld.errors, ld.notes


def _note_missing_us(times, notes):
    no_us = [d for _, d, f in times if "Us" not in f]
    if no_us and len(no_us) < len(times):
        notes.append(f"no Us in {len(no_us)} of {len(times)} time directories "
                     f"(e.g. {no_us[0]}/Us): no time-averaged velocity arrows")

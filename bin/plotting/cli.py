# The plotBed command: options, loading, the analyses, the figure jobs, plotBed.json.
"""Plot a finished 2-D hardSphereFoam case.

Usage: bin/plotBed [--snapshots N] [--from TIME] [--bubble-threshold EPS]
                   [--bubble-height Y] [--animation] <caseDir>

Writes into <caseDir>/postProcessing/ and prints the path of every file written, one a line:
  particles.png            up to N (6) particle snapshots coloured by speed |v|
  voidFraction.png         gas void fraction at the last write time (+ time average),
                           with mean solids velocity Us arrows where Us is written
  pressureDrop.png         bed pressure drop vs time, running mean, buoyant weight per area
  pressureSpectrum.png     power spectral density of the pressure drop from --from on
                           (Welch: Hann window, 7+ half-overlapping segments of a power
                           of two), the dominant frequency marked (and printed)
  bedHeight.png            bed surface (top of the highest cell row of mean void fraction
                           < 0.9) and solids mass centre per write time; flowStructure.dat's
                           massCentre when the run wrote it
  bubbles.png              bubbles: 4-connected regions of void fraction > EPS (0.8, as
                           Kuipers and Hoomans) of at least 4 cells, the region touching
                           the top (freeboard) left out; diameter sqrt(4A/pi) vs height,
                           rise velocity vs diameter with Davidson's 0.711 sqrt(g d_b)
  energyFractions.png      energy fractions f_i (eq. 2.64) and the closure error
  granularTemperature.png  granular temperature Theta, log colour scale (+ time average)
  voidFractionHistograms.png  when the run has probes
  plotBed.json             the numbers: dominant frequency, bubble statistics, bed height,
                           the verdict's numbers
At the end the verdict (on stderr): the regime (fixed bed below u_mf; no bubbles; slugging
when a bubble of 2/3 of the width or more is there at a quarter of the write times or
more; bubbling), bubble count and size, dp/W, bed surface, frequency, cost.
  particles.mp4            with --animation: every snapshot a frame, 10 per second
                           (particles.gif when ffmpeg is not installed)

Bubbles are matched between successive write times: a bubble's successor is the nearest
one whose centroid lies above it within 2 of its diameters; rise velocity = centroid rise
/ write interval. Bubble frequency: matched bubbles crossing the height Y (default half
the mean bed surface) per second of the analysed write times (those from --from on).

Inputs (all checked before anything is drawn; every problem is reported, exit status 1):
  postProcessing/summary.json          gridCellsX gridCellsY domainMinX domainMaxX
                                       domainMinY domainMaxY pressureDropMean
                                       pressureDropStd buoyantWeightPerArea
  postProcessing/bedPressureDrop.dat   '# time pressureDrop runningMean ...' + rows
  postProcessing/energyBudget.dat      '# time ... closureError fKin fRot fPot fDsp ...'
                                       (columns found by name, never by position)
  postProcessing/flowStructure.dat     optional, '# time ... massCentre ...'
  constant/polyMesh, <time>/alpha <time>/Theta [<time>/Us]
                                       OpenFOAM fields, ASCII or binary (also .gz), every
                                       numeric time directory except 0, read by VTK's
                                       vtkOpenFOAMReader through <caseDir>/*.foam
                                       (case.foam is created, and said so, when missing)
  postProcessing/particles/particles_<n>.h5  /position /velocity /radius, attribute time

Snapshots are chosen evenly over the particle files in file-number order, always ending
with the last one; --from TIME keeps only files whose time attribute is >= TIME.
"""

import json
import os
import sys

import numpy as np

from .bedHeight import bed_height_series, fig_bed_height
from .bubbles import BUBBLE_THRESHOLD, bubble_statistics
from .common import PROG, InputError
from .load import load_case
from .spectrum import pressure_spectrum, spectrum_summary
from .verdict import verdict

OPTIONS = {"--snapshots": ("nsnap", int, "a positive integer"),
           "--from": ("t_from", float, "a time"),
           "--bubble-threshold": ("threshold", float, "a void fraction in (0, 1)"),
           "--bubble-height": ("height", float, "a height [m]")}


def usage(msg=None):
    if msg:
        print(f"{PROG}: {msg}", file=sys.stderr)
    print(f"usage: {PROG} [--snapshots N] [--from TIME] [--bubble-threshold EPS] "
          "[--bubble-height Y] [--animation] <caseDir>", file=sys.stderr)
    return 2


def _valid(key, v):
    return {"nsnap": v >= 1, "threshold": 0 < v < 1}.get(key, np.isfinite(v))


def parse(argv):
    """(options dict, None) or (None, exit status) for help and bad arguments."""
    opt = {"nsnap": 6, "t_from": None, "threshold": BUBBLE_THRESHOLD, "height": None,
           "animation": False, "args": []}
    it = iter(argv)
    for a in it:
        if a in ("-h", "--help"):
            print(__doc__)
            return None, 0
        if a in OPTIONS:
            key, conv, what = OPTIONS[a]
            try:
                opt[key] = conv(next(it, None))
            except (TypeError, ValueError):
                return None, usage(f"{a} needs {what}")
            if not _valid(key, opt[key]):
                return None, usage(f"{a} needs {what}")
        elif a == "--animation":
            opt["animation"] = True
        elif a.startswith("-") and not os.path.exists(a):
            return None, usage(f"unknown option {a}")
        else:
            opt["args"].append(a)
    if len(opt["args"]) != 1:
        return None, usage()
    return opt, None


def report_errors(errors, case):
    shown = 30
    for e in errors[:shown]:
        print(f"{PROG}: error: {e}", file=sys.stderr)
    if len(errors) > shown:
        print(f"{PROG}: error: ... and {len(errors) - shown} more", file=sys.stderr)
    print(f"{PROG}: nothing written: {len(errors)} problem(s) with the data of {case}",
          file=sys.stderr)


def analyse(data, opt, notes):
    """The numbers behind the new figures: spectrum (None when impossible, noted), bed
    height, bubble statistics."""
    s, times = data["summary"], data["times"]
    try:
        spectrum = pressure_spectrum(data["pressure"], opt["t_from"])
    except InputError as e:
        notes.append(f"no pressureSpectrum.png: {e}")
        spectrum = None
    heights = bed_height_series(s, times)
    height = opt["height"]
    if height is None:
        height = s["domainMinY"] + 0.5 * float(np.mean(heights["surface"]))
    bubbles = bubble_statistics(s, times, opt["threshold"], height, opt["t_from"])
    return {"pressureSpectrum": spectrum, "bedHeight": heights, "bubbles": bubbles}


def write_json(path, results, verdict_numbers):
    sp = results["pressureSpectrum"]
    out = {"pressureSpectrum": spectrum_summary(sp) if sp else None,
           "bedHeight": results["bedHeight"], "bubbles": results["bubbles"],
           "verdict": verdict_numbers}
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


def main(argv):
    opt, status = parse(argv)
    if opt is None:
        return status
    case = opt["args"][0]
    if not os.path.isdir(case):
        print(f"{PROG}: error: case directory {case} does not exist", file=sys.stderr)
        return 1
    data, errors, notes = load_case(case, opt["nsnap"], opt["t_from"])
    results = analyse(data, opt, notes) if not errors else None
    for n in notes:
        print(f"{PROG}: note: {n}", file=sys.stderr)
    if errors:
        report_errors(errors, case)
        return 1
    from .jobs import run_jobs
    out_dir = os.path.join(case, "postProcessing")
    lines, numbers = verdict(data["summary"], results, opt["t_from"])
    write_json(os.path.join(out_dir, "plotBed.json"), results, numbers)
    print(os.path.join(out_dir, "plotBed.json"), flush=True)
    sp = results["pressureSpectrum"]
    if sp:
        print(f"{PROG}: dominant pressure-drop frequency {sp['dominantFrequency']:.4g} Hz "
              f"(resolution {sp['frequencyResolution']:.3g} Hz)", file=sys.stderr)
    status = run_jobs(case, data, results, opt, out_dir)
    print("\n".join(lines), file=sys.stderr, flush=True)
    return status

# The figure jobs of plotBed: each drawn on its own, a failure reported without stopping the rest.
import os
import sys

from .animation import animation_name, write_animation
from .bedFigures import fig_particles, fig_theta, fig_void
from .bedHeight import fig_bed_height
from .bubbleFigures import fig_bubbles
from .common import PROG
from .seriesFigures import fig_energy, fig_histograms, fig_pressure
from .spectrum import fig_spectrum


def job_list(plt, case, data, results, opt):
    """[(file name, function of the output path)] of every figure this case gets."""
    name = os.path.basename(os.path.abspath(case))
    s, times = data["summary"], data["times"]
    jobs = [("particles.png", lambda o: fig_particles(plt, name, s, data["particles"], o)),
            ("voidFraction.png", lambda o: fig_void(plt, name, s, times, o)),
            ("pressureDrop.png", lambda o: fig_pressure(plt, name, s, data["pressure"], o)),
            ("bedHeight.png", lambda o: fig_bed_height(plt, name, results["bedHeight"],
                                                       data["flow"], o)),
            ("bubbles.png", lambda o: fig_bubbles(plt, name, s, times, results["bubbles"], o)),
            ("energyFractions.png", lambda o: fig_energy(plt, name, data["energy"], o)),
            ("granularTemperature.png", lambda o: fig_theta(plt, name, s, times, o))]
    if results["pressureSpectrum"] is not None:
        jobs.append(("pressureSpectrum.png",
                     lambda o: fig_spectrum(plt, name, results["pressureSpectrum"], o)))
    if data["histograms"] is not None:
        jobs.append(("voidFractionHistograms.png",
                     lambda o: fig_histograms(plt, name, data["histograms"], o)))
    if opt["animation"]:
        jobs.append((animation_name(), lambda o: write_animation(
            plt, case, name, s, data["particleFiles"], o)))
    return jobs


def run_jobs(case, data, results, opt, out_dir):
    """Draws every job, prints each file written; exit status 1 when one failed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    jobs = job_list(plt, case, data, results, opt)
    failed = []
    for fname, fn in jobs:
        out = os.path.join(out_dir, fname)
        try:
            fn(out)
        except Exception as e:  # report, keep drawing the others
            plt.close("all")
            failed.append(f"{fname}: {type(e).__name__}: {e}")
            continue
        print(out, flush=True)
    for f in failed:
        print(f"{PROG}: error: could not draw {f}", file=sys.stderr)
    if failed:
        print(f"{PROG}: {len(jobs) - len(failed)} of {len(jobs)} figures written",
              file=sys.stderr)
        return 1
    return 0

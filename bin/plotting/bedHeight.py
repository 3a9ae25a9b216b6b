# Bed height over time: bed surface and solids mass centre from the void fraction, flowStructure.dat.
import numpy as np

from .common import decimate, save
from .layout import as_grid, centres, grid

BED_SURFACE_EPS = 0.9      # the bed ends at the highest cell row of mean eps below this


def bed_surface(s, alpha):
    """Top edge of the highest cell row whose width-averaged void fraction is below
    BED_SURFACE_EPS (the domain floor when there is none)."""
    rows = np.nonzero(as_grid(s, alpha).mean(axis=1) < BED_SURFACE_EPS)[0]
    return float(grid(s)[1][rows[-1] + 1]) if rows.size else float(s["domainMinY"])


def mass_centre(s, alpha):
    """Height of the solids' centre of mass, sum (1 - eps) y / sum (1 - eps), above the floor
    (the cells are equal)."""
    solids = 1.0 - as_grid(s, alpha)
    total = solids.sum()
    yc = centres(s)[1] - s["domainMinY"]
    return float((solids.sum(axis=1) * yc).sum() / total) if total > 0 else float("nan")


def bed_height_series(s, times):
    """Per write time the bed surface and the solids' mass centre from the fields."""
    return {"time": [t for t, _, _ in times],
            "surface": [bed_surface(s, f["alpha"]) - s["domainMinY"] for _, _, f in times],
            "massCentre": [mass_centre(s, f["alpha"]) for _, _, f in times],
            "surfaceVoidFraction": BED_SURFACE_EPS}


def fig_bed_height(plt, case_name, h, flow, out):
    fig, ax = plt.subplots(figsize=(9, 4.8), layout="constrained")
    ax.plot(h["time"], h["surface"], "o-", color="tab:blue", lw=1.4, ms=4,
            label=rf"bed surface (fields: top of the last row with $\bar\varepsilon$ < "
                  f"{h['surfaceVoidFraction']})")
    ax.plot(h["time"], h["massCentre"], "s-", color="tab:orange", lw=1.2, ms=4,
            label="solids mass centre (fields)")
    if flow is not None:
        ax.plot(*decimate(flow["time"], flow["massCentre"]), color="tab:green", lw=1.0,
                label="bed mass centre, eq. 3.8 (flowStructure.dat, particles)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("height above the floor [m]")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    ax.set_title(f"{case_name}: bed height", fontsize=12)
    save(fig, out)

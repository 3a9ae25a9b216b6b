# bubbles.png: bubbles of one write time, diameter against height, rise velocity against diameter.
import numpy as np

from .common import fmt_t, save
from .layout import as_grid, centres, grid

G = 9.81                   # m/s^2, for Davidson's rise velocity


def _snapshot(ax, s, times, stats):
    """The write time with the most bubbles: void fraction, the threshold's contour and
    the centroids."""
    k = int(np.argmax([p["count"] for p in stats["perTime"]]))
    t = stats["perTime"][k]["time"]
    alpha = next(f["alpha"] for tt, _, f in times if tt == t)
    x, y = grid(s)
    ax.pcolormesh(x, y, as_grid(s, alpha), cmap="viridis", vmin=0.35, vmax=1.0, shading="flat")
    if np.ptp(alpha) > 0:
        ax.contour(*centres(s), as_grid(s, alpha), levels=[stats["threshold"]], colors="w",
                   linewidths=1.0)
    for b in stats["perTime"][k]["bubbles"]:
        ax.plot(b["x"], b["y"], "+", color="tab:red", ms=9, mew=2)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"t = {fmt_t(t)} s: {stats['perTime'][k]['count']} bubbles", fontsize=10)


def _diameter_height(ax, stats):
    d = [b["diameter"] for p in stats["perTime"] for b in p["bubbles"]]
    y = [b["y"] for p in stats["perTime"] for b in p["bubbles"]]
    ax.plot(d, y, "o", color="tab:blue", ms=4, alpha=0.7)
    ax.axhline(stats["frequencyHeight"], color="0.5", ls=":", lw=1.0,
               label="frequency height")
    ax.set_xlabel(r"equivalent diameter $d_b = \sqrt{4A/\pi}$ [m]")
    ax.set_ylabel("centroid height y [m]")
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(f"{len(d)} bubbles in {len(stats['perTime'])} write times", fontsize=10)


def _rise_velocity(ax, stats):
    r = stats["rises"]
    d = np.array([b["diameter"] for b in r])
    u = np.array([b["riseVelocity"] for b in r])
    ax.plot(d, u, "o", color="tab:orange", ms=4, alpha=0.8, label="matched bubbles")
    dmax = max(float(d.max()) if d.size else 0.0, 0.02)
    dd = np.linspace(0, 1.1 * dmax, 100)
    ax.plot(dd, 0.711 * np.sqrt(G * dd), "k--", lw=1.2,
            label=r"Davidson $u_b = 0.711\sqrt{g d_b}$")
    ax.set_xlabel(r"$d_b$ [m]")
    ax.set_ylabel(r"rise velocity $u_b$ [m/s]")
    ax.set_xlim(0, 1.1 * dmax)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    f = stats["frequency"]
    ax.set_title(f"{len(r)} rises; frequency at y = {stats['frequencyHeight']:.3g} m: "
                 + (f"{f:.3g} 1/s" if f is not None else "n/a"), fontsize=10)


def fig_bubbles(plt, case_name, s, times, stats, out):
    fig, axes = plt.subplots(1, 3, figsize=(14, 5.2), layout="constrained",
                             gridspec_kw={"width_ratios": [1, 1.3, 1.3]})
    _snapshot(axes[0], s, times, stats)
    _diameter_height(axes[1], stats)
    _rise_velocity(axes[2], stats)
    fig.suptitle(f"{case_name}: bubbles, $\\varepsilon$ > {stats['threshold']} in at least "
                 f"{stats['minCells']} 4-connected cells (freeboard left out)", fontsize=12)
    save(fig, out)

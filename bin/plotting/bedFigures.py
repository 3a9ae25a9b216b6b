# Bed pictures: particle snapshots, void fraction with solids velocity, granular temperature.
import numpy as np

from .common import fmt_t, save
from .layout import as_grid, bed_figure, centres, frame, grid, suptitle

ALPHA_RANGE = (0.35, 1.0)


def speed_norm(snaps):
    """Colour scale of particle speed: 0 to the 99th percentile over all snapshots."""
    from matplotlib.colors import Normalize
    allspeed = np.concatenate([p["speed"] for p in snaps])
    vmax = float(np.percentile(allspeed, 99.0)) if allspeed.size else 1.0
    if not vmax > 0:
        vmax = float(allspeed.max()) if allspeed.size and allspeed.max() > 0 else 1e-3
    extend = "max" if allspeed.size and allspeed.max() > vmax else "neither"
    return Normalize(0.0, vmax), extend


def draw_snapshot(ax, p, cmap, norm):
    """The particles of one snapshot as disks of their size, coloured by speed."""
    from matplotlib.collections import EllipseCollection
    d = 2.0 * p["radius"]
    coll = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=p["position"],
                             offset_transform=ax.transData, cmap=cmap, norm=norm,
                             linewidths=0, antialiaseds=True)
    coll.set_array(p["speed"])
    ax.add_collection(coll)
    return coll


def particle_count(snaps):
    counts = sorted({p["radius"].size for p in snaps})
    return f"{counts[0]}" if len(counts) == 1 else f"{counts[0]}-{counts[-1]}"


def fig_particles(plt, case_name, s, snaps, out):
    fig, axes, cax = bed_figure(plt, s, len(snaps), 8.0, 0.7)
    norm, extend = speed_norm(snaps)
    cmap = plt.get_cmap("viridis")
    coll = None
    for k, (ax, p) in enumerate(zip(axes, snaps)):
        coll = draw_snapshot(ax, p, cmap, norm)
        frame(ax, s, ylabel=(k == 0))
        ax.set_title(f"t = {fmt_t(p['time'])} s", fontsize=11)
    cb = fig.colorbar(coll, cax=cax, extend=extend)
    cb.set_label("particle speed |v| [m/s]")
    suptitle(fig, f"{case_name}: {particle_count(snaps)} particles coloured by speed")
    save(fig, out)


def _us_arrows(ax, s, alpha, us, label):
    """Mean solids velocity arrows on about 12 columns, only where there are solids."""
    nx = s["gridCellsX"]
    xc, yc = centres(s)
    step = max(1, int(round(nx / 12)))
    X, Y = np.meshgrid(xc[::step], yc[::step])
    U = as_grid(s, us[:, 0])[::step, ::step]
    V = as_grid(s, us[:, 1])[::step, ::step]
    solid = as_grid(s, alpha)[::step, ::step] < 0.95
    if not solid.any():
        return
    speed = np.hypot(U, V)[solid]
    ref = float(np.percentile(speed, 90)) if speed.size else 0.0
    if not ref > 0:
        return
    dx = (s["domainMaxX"] - s["domainMinX"]) / nx * step
    q = ax.quiver(X[solid], Y[solid], U[solid], V[solid], color="white", angles="xy",
                  scale_units="xy", scale=ref / (0.9 * dx), width=0.006, headwidth=3.5,
                  alpha=0.9, edgecolor="k", linewidth=0.3)
    ax.quiverkey(q, 0.5, 1.015, ref, f"{label} {ref:.2g} m/s",
                 labelpos="E", coordinates="axes", fontproperties={"size": 8})


def average_title(times):
    return (f"time average {fmt_t(times[0][0])}-{fmt_t(times[-1][0])} s\n"
            f"({len(times)} write times)")


def _mean_us(times, a_mean):
    """Solids-fraction weighted time average <(1-alpha) Us> / <1-alpha>, None without Us."""
    if not all("Us" in f for _, _, f in times):
        return None
    num = np.mean([(1 - f["alpha"])[:, None] * f["Us"] for _, _, f in times], axis=0)
    return num / np.maximum(1 - a_mean, 1e-12)[:, None]


def fig_void(plt, case_name, s, times, out):
    x, y = grid(s)
    t_last, _, last = times[-1]
    panels = [(last["alpha"], f"t = {fmt_t(t_last)} s", last.get("Us"), "Us")]
    if len(times) >= 2:
        a_mean = np.mean([f["alpha"] for _, _, f in times], axis=0)
        panels.append((a_mean, average_title(times), _mean_us(times, a_mean), "<Us>"))
    fig, axes, cax = bed_figure(plt, s, len(panels), 7.0, 1.0)
    mesh = None
    for k, (ax, (a, title, us, ulabel)) in enumerate(zip(axes, panels)):
        mesh = ax.pcolormesh(x, y, as_grid(s, a), cmap="viridis",
                             vmin=ALPHA_RANGE[0], vmax=ALPHA_RANGE[1], shading="flat")
        frame(ax, s, ylabel=(k == 0))
        ax.set_title(title, fontsize=10, pad=16 if us is not None else 6)
        if us is not None:
            _us_arrows(ax, s, a, us, ulabel)
    low = min(float(np.nanmin(a)) for a, _, _, _ in panels) < ALPHA_RANGE[0]
    cb = fig.colorbar(mesh, cax=cax, extend="min" if low else "neither")
    cb.set_label(r"gas void fraction $\varepsilon$ [-]")
    suptitle(fig, f"{case_name}: void fraction ({s['gridCellsX']} x {s['gridCellsY']} cells)")
    save(fig, out)


def _log_range(panels):
    pos = np.concatenate([a[a > 0] for a, _ in panels])
    if not pos.size:
        return pos, 1e-8, 1e-2
    vmax = float(pos.max())
    vmin = max(float(pos.min()), vmax * 1e-6)
    return pos, (vmax / 10.0 if vmin >= vmax else vmin), vmax


def fig_theta(plt, case_name, s, times, out):
    from matplotlib.colors import LogNorm
    x, y = grid(s)
    t_last, _, last = times[-1]
    panels = [(last["Theta"], f"t = {fmt_t(t_last)} s")]
    if len(times) >= 2:
        panels.append((np.mean([f["Theta"] for _, _, f in times], axis=0),
                       average_title(times)))
    pos, vmin, vmax = _log_range(panels)
    norm = LogNorm(vmin=vmin, vmax=vmax, clip=False)
    cmap = plt.get_cmap("inferno").copy()
    cmap.set_bad("0.82")
    fig, axes, cax = bed_figure(plt, s, len(panels), 7.0, 0.85)
    mesh = None
    for k, (ax, (a, title)) in enumerate(zip(axes, panels)):
        m = np.ma.masked_where(~(a > 0), a)
        mesh = ax.pcolormesh(x, y, as_grid(s, m), cmap=cmap, norm=norm, shading="flat")
        frame(ax, s, ylabel=(k == 0))
        ax.set_title(title, fontsize=10)
    low = bool(pos.size) and float(pos.min()) < vmin
    cb = fig.colorbar(mesh, cax=cax, extend="min" if low else "neither")
    cb.set_label(r"granular temperature $\Theta$ [m$^2$/s$^2$]")
    note = " (no positive values)" if not pos.size else ""
    suptitle(fig, f"{case_name}: granular temperature{note}, grey: $\\Theta \\leq 0$")
    save(fig, out)

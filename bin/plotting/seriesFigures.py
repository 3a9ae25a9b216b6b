# Time-series pictures: bed pressure drop, energy fractions, void-fraction histograms.
import numpy as np

from .common import MAX_POINTS, decimate, fmt_t, save

FRACTIONS = (("fKin", r"$f_{kin}$", "tab:red"), ("fRot", r"$f_{rot}$", "tab:orange"),
             ("fPot", r"$f_{pot}$", "tab:blue"), ("fDsp", r"$f_{dsp}$", "tab:green"))


def _pressure_range(ax, t, sig, W):
    """y range of the bulk of the signal (a start-up peak must not squash the bubbling),
    with the extremes left outside named."""
    dp = sig[np.isfinite(sig)]
    if not dp.size:
        return
    lo, hi = np.percentile(dp, [0.2, 99.8])
    lo, hi = min(lo, W), max(hi, W)
    pad = 0.08 * (hi - lo) if hi > lo else max(1.0, 0.1 * abs(hi))
    ax.set_ylim(lo - pad, hi + pad)
    off = [(sig[i], t[i]) for i in (np.nanargmax(sig), np.nanargmin(sig))
           if not lo - pad <= sig[i] <= hi + pad]
    if off:
        ax.text(0.5, 0.015, "off scale: " + ", ".join(
            f"{v:.4g} Pa at t = {fmt_t(tv)} s" for v, tv in off),
            transform=ax.transAxes, ha="center", va="bottom", fontsize=8, color="0.3")


def _pressure_box(ax, s):
    m, sd, W = s["pressureDropMean"], s["pressureDropStd"], s["buoyantWeightPerArea"]
    txt = (f"mean $\\bar{{p}}$ = {m:.4g} Pa\n"
           f"std $s$ (eq. 2.56) = {sd:.4g} Pa\n"
           f"$\\bar{{p}}$ / weight = {m / W:.4f}" if W else
           f"mean = {m:.4g} Pa\nstd s (eq. 2.56) = {sd:.4g} Pa")
    ax.text(0.985, 0.97, txt, transform=ax.transAxes, ha="right", va="top", fontsize=10,
            bbox=dict(boxstyle="round", fc="white", ec="0.6", alpha=0.9))


def fig_pressure(plt, case_name, s, p, out):
    t = p["time"]
    fig, ax = plt.subplots(figsize=(10, 4.8), layout="constrained")
    ax.plot(*decimate(t, p["pressureDrop"]), color="0.45", lw=0.6, label=r"$\Delta p(t)$")
    rm = p["runningMean"]
    if "runningStd" in p:
        rs = p["runningStd"]
        k = max(1, -(-len(t) // MAX_POINTS))
        ax.fill_between(t[::k], (rm - rs)[::k], (rm + rs)[::k], color="tab:blue",
                        alpha=0.12, lw=0, label="running mean ± running std")
    ax.plot(*decimate(t, rm), color="tab:blue", lw=1.6, label="running mean")
    W = s["buoyantWeightPerArea"]
    ax.axhline(W, color="tab:red", lw=1.4, ls="--",
               label=f"buoyant weight per area {W:.4g} Pa")
    _pressure_range(ax, t, p["pressureDrop"], W)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"bed pressure drop $\Delta p$ [Pa]")
    ax.set_xlim(t[0], t[-1])
    _pressure_box(ax, s)
    ax.legend(loc="upper left", fontsize=9, framealpha=0.9)
    ax.grid(alpha=0.3)
    ax.set_title(f"{case_name}: bed pressure drop, t = {fmt_t(t[0])}-{fmt_t(t[-1])} s "
                 f"({len(t)} samples)", fontsize=12)
    save(fig, out)


def _closure_panel(axc, t, e, total):
    axc.plot(*decimate(t, e["closureError"]), color="k", lw=1.0, label="closureError")
    axc.plot(*decimate(t, 1.0 - total), color="tab:purple", lw=0.8, ls="--",
             label=r"$1 - \sum f_i$")
    axc.axhline(0, color="0.5", lw=0.6)
    axc.set_ylabel("closure error [-]")
    axc.set_xlabel("t [s]")
    axc.grid(alpha=0.3)
    axc.legend(loc="upper right", fontsize=8, ncol=2)
    emax = np.nanmax(np.abs(e["closureError"])) if t.size else float("nan")
    axc.text(0.01, 0.92, f"max |closureError| = {emax:.3g}", transform=axc.transAxes,
             va="top", fontsize=8)
    axc.set_xlim(t[0], t[-1])


def fig_energy(plt, case_name, e, out):
    t = e["time"]
    fig, (ax, axc) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True, layout="constrained",
                                  gridspec_kw={"height_ratios": [3, 1]})
    total = np.zeros_like(t)
    for col, label, color in FRACTIONS:
        ax.plot(*decimate(t, e[col]), color=color, lw=1.3, label=label)
        total += e[col]
    ax.set_ylabel(r"energy fraction $f_i$ [-]")
    ax.legend(loc="best", fontsize=10, ncol=2, framealpha=0.9)
    ax.grid(alpha=0.3)
    ax.set_title(f"{case_name}: energy budget, "
                 r"$f_i = E_i / (E^0_{tot} + E_{drg} + E_{buoy})$ (eq. 2.64)", fontsize=12)
    _closure_panel(axc, t, e, total)
    save(fig, out)


def fig_histograms(plt, case_name, h, out):
    """Void-fraction histograms at the probes (as the thesis's Figs. 3.7 and 3.20)."""
    fig, ax = plt.subplots(figsize=(8, 5), layout="constrained")
    eps = h["voidFraction"]
    width = eps[1] - eps[0] if eps.size > 1 else 1.0
    probes = sorted((c for c in h if c.startswith("probe")), key=lambda c: int(c[5:]))
    for c in probes:
        ax.step(eps, h[c], where="mid", lw=1.3, label=c)
    ax.set_xlim(0, 1)
    ax.set_xlabel(r"void fraction $\varepsilon$ [-]")
    ax.set_ylabel("probability density [-]")
    ax.set_title(f"{case_name}: void fraction at the probes (bins of {width:.3g})", fontsize=12)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=9)
    save(fig, out)

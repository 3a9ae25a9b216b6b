# Shared pieces of bin/plotBed: the input-error type, time formatting, series decimation.
import os

import numpy as np

PROG = "plotBed"
MAX_POINTS = 5000          # at most this many points per plotted time series
DPI = 150


class InputError(Exception):
    """A problem with the case's data; the message names the file (and column/key)."""


def rel(case, path):
    """Path relative to the case directory, for messages."""
    try:
        return os.path.relpath(path, case)
    except ValueError:
        return path


def fmt_t(t):
    return f"{t:.4g}"


def choose(n, k):
    """k indices spread evenly over range(n), the last one always included."""
    if n <= k:
        return list(range(n))
    return sorted(set(int(round(i)) for i in np.linspace(0, n - 1, k)))


def decimate(t, y, max_points=MAX_POINTS):
    """At most max_points of (t, y): per bin the minimum and maximum, in time order, so
    the envelope of a noisy signal (pressure-drop peaks) survives."""
    n = len(t)
    if n <= max_points:
        return t, y
    bins = max_points // 2 - 1
    k = -(-n // bins)
    m = (n // k) * k
    blocks = y[:m].reshape(-1, k)
    base = np.arange(0, m, k)
    with np.errstate(invalid="ignore"):
        lo = base + np.nanargmin(np.where(np.isnan(blocks), np.inf, blocks), axis=1)
        hi = base + np.nanargmax(np.where(np.isnan(blocks), -np.inf, blocks), axis=1)
    idx = np.unique(np.concatenate([lo, hi, [0, n - 1]]))
    return t[idx], y[idx]


def save(fig, out):
    """Write a figure and free it."""
    import matplotlib.pyplot as plt
    fig.savefig(out, dpi=DPI)
    plt.close(fig)

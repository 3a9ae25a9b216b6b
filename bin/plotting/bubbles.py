# Bubble analysis on the void-fraction fields: 4-connected regions, tracking, rise velocity.
from collections import deque

import numpy as np

BUBBLE_THRESHOLD = 0.8     # eps above which a cell is bubble (Kuipers 1992, Hoomans 1996)
MIN_BUBBLE_CELLS = 4       # a smaller region (below 2 x 2 cells) is not resolved as a bubble
MATCH_DIAMETERS = 2.0      # a bubble's successor lies within this many of its diameters


def label_regions(mask):
    """Labels 1..n of the 4-connected regions of True cells of a 2-D array (0 elsewhere)."""
    labels = np.zeros(mask.shape, dtype=int)
    n = 0
    for start in zip(*np.nonzero(mask)):
        if labels[start]:
            continue
        n += 1
        labels[start] = n
        todo = deque([start])
        while todo:
            i, j = todo.popleft()
            for a, b in ((i - 1, j), (i + 1, j), (i, j - 1), (i, j + 1)):
                if 0 <= a < mask.shape[0] and 0 <= b < mask.shape[1] and mask[a, b] \
                        and not labels[a, b]:
                    labels[a, b] = n
                    todo.append((a, b))
    return labels, n


def find_bubbles(eps, xc, yc, threshold=BUBBLE_THRESHOLD, min_cells=MIN_BUBBLE_CELLS):
    """Bubbles of one void-fraction field eps (ny, nx) on cell centres xc (nx,), yc (ny,):
    4-connected regions of eps > threshold with at least min_cells cells, the freeboard
    (every region touching the top row) left out.  Each: cells, area, diameter
    sqrt(4 A / pi) (2-D equivalent), centroid x, y."""
    labels, n = label_regions(eps > threshold)
    freeboard = set(labels[-1][labels[-1] > 0])
    cell_area = (xc[1] - xc[0] if len(xc) > 1 else 1.0) * (yc[1] - yc[0] if len(yc) > 1 else 1.0)
    out = []
    for k in range(1, n + 1):
        iy, ix = np.nonzero(labels == k)
        if k in freeboard or iy.size < min_cells:
            continue
        area = iy.size * cell_area
        out.append({"cells": int(iy.size), "area": area,
                    "diameter": float(np.sqrt(4.0 * area / np.pi)),
                    "x": float(xc[ix].mean()), "y": float(yc[iy].mean())})
    return out


def match(old, new, max_diameters=MATCH_DIAMETERS):
    """Pairs (i, j): bubble old[i] became new[j], its centroid above the old one and within
    max_diameters old diameters; nearest pairs first, each bubble at most once."""
    pairs = []
    for i, b in enumerate(old):
        for j, c in enumerate(new):
            d = np.hypot(c["x"] - b["x"], c["y"] - b["y"])
            if c["y"] > b["y"] and d <= max_diameters * b["diameter"]:
                pairs.append((d, i, j))
    used_i, used_j, out = set(), set(), []
    for _, i, j in sorted(pairs):
        if i not in used_i and j not in used_j:
            used_i.add(i)
            used_j.add(j)
            out.append((i, j))
    return sorted(out)


def track(series, height):
    """Rise of the bubbles between successive write times of series [(t, bubbles)]:
    per matched pair its height (mean of the two centroids), diameter (mean), rise
    velocity; and the crossings of `height` (old centroid below, new one at or above)."""
    rises, crossings = [], 0
    for (t0, old), (t1, new) in zip(series, series[1:]):
        for i, j in match(old, new):
            b, c = old[i], new[j]
            rises.append({"time": 0.5 * (t0 + t1), "y": 0.5 * (b["y"] + c["y"]),
                          "diameter": 0.5 * (b["diameter"] + c["diameter"]),
                          "riseVelocity": (c["y"] - b["y"]) / (t1 - t0)})
            crossings += b["y"] < height <= c["y"]
    return rises, crossings


def bubble_statistics(s, times, threshold, height, t_from=None):
    """Bubbles of every write time (from t_from on), their rise and the bubble frequency
    at `height` (crossings per second over the analysed span), as plotBed.json holds them."""
    from .layout import as_grid, centres
    xc, yc = centres(s)
    series = [(t, find_bubbles(as_grid(s, f["alpha"]), xc, yc, threshold))
              for t, _, f in times if t_from is None or t >= t_from]
    rises, crossings = track(series, height)
    span = series[-1][0] - series[0][0] if len(series) > 1 else 0.0
    return {"threshold": threshold, "minCells": MIN_BUBBLE_CELLS,
            "matchDiameters": MATCH_DIAMETERS, "frequencyHeight": height,
            "frequency": crossings / span if span > 0 else None, "crossings": crossings,
            "span": span,
            "perTime": [{"time": t, "count": len(bs), "bubbles": bs} for t, bs in series],
            "rises": rises}

"""Granular temperature around bubbles (the thesis's chapter 5, Figs. 5.2-5.4 and A5.2-A5.3): the mean
Theta in the cells just below each bubble (its wake) and just above it (its roof), against the emulsion's.
Bubbles are bin/plotting's: 4-connected regions of void fraction above 0.8 of at least 4 cells, the
freeboard (regions touching the top row) left out."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'bin'))
from plotting.bubbles import BUBBLE_THRESHOLD, MIN_BUBBLE_CELLS, label_regions  # noqa: E402


def wake_and_roof(eps, theta, depth=2, threshold=BUBBLE_THRESHOLD, min_cells=MIN_BUBBLE_CELLS):
    """eps, theta: (ny, nx) fields. Returns (wake, roof, emulsion) mean Theta, or None without a bubble:
    wake cells lie within `depth` cells below a bubble's lowest cell in each of its columns, roof cells
    within `depth` above its highest, both outside bubbles; emulsion: every other cell below
    threshold under the highest bubble-free row of the bed (the freeboard's region left out)."""
    labels, n = label_regions(eps > threshold)
    freeboard = set(labels[-1][labels[-1] > 0])
    wake, roof = np.zeros(eps.shape, bool), np.zeros(eps.shape, bool)
    found = False
    for k in range(1, n + 1):
        if k in freeboard:
            continue
        iy, ix = np.nonzero(labels == k)
        if iy.size < min_cells:
            continue
        found = True
        for col in np.unique(ix):
            rows = iy[ix == col]
            wake[max(rows.min() - depth, 0):rows.min(), col] = True
            roof[rows.max() + 1:rows.max() + 1 + depth, col] = True
    if not found:
        return None
    dense = eps <= threshold
    top = np.isin(labels, list(freeboard)) if freeboard else np.zeros(eps.shape, bool)
    below_freeboard = np.cumsum(top, axis=0) == 0          # under the freeboard in each column
    wake &= dense
    roof &= dense
    emulsion = dense & ~wake & ~roof & below_freeboard
    if not (wake.any() and roof.any() and emulsion.any()):
        return None
    return float(theta[wake].mean()), float(theta[roof].mean()), float(theta[emulsion].mean())


def case_wake_ratios(folder, t0, nx, ny, window=1.0):
    """Over the write times after t0 of a case on an nx x ny block grid: the wake's and the roof's mean
    Theta over the emulsion's, averaged over the snapshots with a bubble, each with the standard error of
    the means of `window`-s blocks of snapshots (snapshots 0.1 s apart are correlated; blocks of 1 s
    are about independent). Returns {'thetaWakeToEmulsion': (mean, err), 'thetaRoofToEmulsion': ...,
    'snapshots': number with a bubble, 'of': number read}."""
    from studyStats import read_cell_field, standard_error, time_dirs
    rows, read = [], 0
    for t, d in time_dirs(folder):
        if t <= t0 or not all(os.path.isfile(os.path.join(d, f)) for f in ('alpha', 'Theta')):
            continue
        read += 1
        eps = np.broadcast_to(read_cell_field(os.path.join(d, 'alpha')), (nx*ny,)).reshape(ny, nx)
        theta = np.broadcast_to(read_cell_field(os.path.join(d, 'Theta')), (nx*ny,)).reshape(ny, nx)
        got = wake_and_roof(eps, theta)
        if got and got[2] > 0:
            rows.append((t, got[0]/got[2], got[1]/got[2]))
    out = {'snapshots': len(rows), 'of': read}
    for k, name in ((1, 'thetaWakeToEmulsion'), (2, 'thetaRoofToEmulsion')):
        if not rows:
            out[name] = (float('nan'), float('nan'))
            continue
        blocks = {}
        for r in rows:
            blocks.setdefault(int((r[0] - t0)//window), []).append(r[k])
        out[name] = (float(np.mean([r[k] for r in rows])), standard_error([np.mean(b) for b in blocks.values()]))
    return out


def case_bubble_statistics(folder, t0, nx, ny, width, height, g=9.81, max_interval=0.1, t1=float('inf')):
    """Bubbles of every write time in (t0, t1] (bin/plotting's detector and tracking between successive
    writes): the mean number per snapshot, the mean 2-D equivalent diameter (m), the mean rise velocity
    of the tracked pairs (m/s) and the mean of u_b/sqrt(g D_b) over them (2-D theory: 0.5). Writes more
    than max_interval apart give no rise (a bubble moves more than its diameter between them)."""
    from plotting.bubbles import find_bubbles, track
    from studyStats import read_cell_field, time_dirs
    xc, yc = (np.arange(nx) + 0.5)*width/nx, (np.arange(ny) + 0.5)*height/ny
    series = [(t, find_bubbles(np.broadcast_to(read_cell_field(os.path.join(d, 'alpha')), (nx*ny,)).reshape(ny, nx),
                               xc, yc))
              for t, d in time_dirs(folder) if t0 < t <= t1 + 1e-9 and os.path.isfile(os.path.join(d, 'alpha'))]
    spacing = float(np.median(np.diff([t for t, _ in series]))) if len(series) > 1 else float('inf')
    rises = track(series, height/2)[0] if spacing <= max_interval + 1e-9 else []
    sizes = [b['diameter'] for _, bs in series for b in bs]
    rising = [r for r in rises if r['riseVelocity'] > 0]
    nan = float('nan')
    return {'bubblesPerSnapshot': float(np.mean([len(bs) for _, bs in series])) if series else nan,
            'bubbleDiameter': float(np.mean(sizes)) if sizes else nan,
            'bubbleRiseVelocity': float(np.mean([r['riseVelocity'] for r in rising])) if rising else nan,
            'bubbleRiseCoefficient': float(np.mean([r['riseVelocity']/np.sqrt(g*r['diameter']) for r in rising]))
            if rising else nan, 'bubbleRises': len(rising), 'snapshots': len(series)}

#!/usr/bin/python3
"""The jet study against the thesis's chapter 5, section 3.1: per cell the time-averaged granular
temperature (ThetaMean, the grid cell as the reference volume as the thesis's) over the bed, its lateral
profiles and their shapes, and each statement of the chapter's text (thesis/chapter5.csv) checked.

Usage: compare.py [--window W] [--out PREFIX] CASE... ; a CASE is a run folder named bubbling,
permanentJet, bubbleString (Table 5.1: 9 x 25 cm), density1.18 or density24.75 (Table 5.3's pair of
section 3.3: 10 x 40 cm), or NAME=FOLDER. Measures (each on its 20 x 40 grid):
  thetaBedMean        mean of ThetaMean over the bed's cells: the rows from the bottom whose median
                      time-averaged solids fraction exceeds 0.1 (bedTop: their top, m)
  thetaMax            its largest value there; thetaMaxToBedMean their ratio
  lateralShape        per cell row up the bed, the lateral profile's shape: M (the centre, the mean
                      of the central 2 of 20 columns, below 0.8 of the lower of the two halves' maxima
                      off them), else gauss (the maximum within the central 4 columns and the centre
                      above both outer quarters' means), else flat; "gauss below M" holds when gauss outnumbers M in the lower
                      half of the bed's rows and M outnumbers gauss in the upper half
  thetaRatio625To375  the row-mean Theta at 6.25 cm over that at 3.75 cm, in each snapshot after the
                      averages' start (bubbling) and of ThetaMean
  bubbles             per snapshot after the averages' start (bin/plotting's detector and tracking):
                      the mean count, equivalent diameter, rise velocity and u_b/sqrt(g D_b)
  thetaWakeToEmulsion, thetaRoofToEmulsion   per snapshot with a bubble, the mean Theta in the two
                      cells below (wake) and above (roof) each bubble over the emulsion's
                      (studies/common/bubbleWake.py), averaged over the snapshots
  thetaWallToCore     over the bed's rows, the mean ThetaMean of the two columns next to each wall over
                      that of the central ten columns (section 3.3's "along the wall")
  massCentre, theta   the bed's mass centre (m) and granular temperature ((m/s)^2) from
                      flowStructure.dat after the averages' start; dpRelativeStd the bed pressure
                      drop's standard deviation over its mean (bedPressureDrop.dat)
The regime cells regime<p>bar-u<u> (Table 5.2, Fig. 5.13; 10 x 80 cm, 20 x 80 cells): dpOverWeight and
dpStdOverWeight, the bed pressure drop less the gas column's weight (rho_g g H, 0.2 W at 21 bar), mean and
standard deviation over the buoyant weight per area (summary.json), massCentre, and bubblesPerSnapshot
(the detector above), after the averages' start.
Uncertainties: the standard error of W-s window means (W default 1 s), from the running means ThetaMean
at the write times. Writes PREFIX.md, PREFIX-statements.csv and PREFIX.png (default jets)."""
import argparse, csv, os, re, sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '..', 'common'))
from bubbleWake import case_bubble_statistics, case_wake_ratios  # noqa: E402
from studyStats import load_tableA1, write_csv, judge, read_cell_field, standard_error, time_dirs, windows  # noqa: E402

NX, NY = 20, 40                                    # every cell's grid
GEOMETRY = {'bubbling': (0.09, 0.25), 'permanentJet': (0.09, 0.25), 'bubbleString': (0.09, 0.25),
            'density1.18': (0.10, 0.40), 'density24.75': (0.10, 0.40)}   # width, height (m)
CELLS = list(GEOMETRY)
REGIME = re.compile(r'regime([0-9.]+)bar-u([0-9.]+)(-[A-Za-z]+)?$')


def grid(values):
    return np.broadcast_to(values, (NX*NY,)).reshape(NY, NX)          # [row j (y), column i (x)]


def averages_start(case):
    text = open(os.path.join(case, 'system', 'controlDict')).read()
    m = re.search(r'timeStart\s+([0-9.eE+-]+)\s*;', text)
    return float(m.group(1)) if m else 0.0


def shape(row):
    c = 0.5*(row[NX//2 - 1] + row[NX//2])
    left, right = row[:NX//2 - 1].max(), row[NX//2 + 1:].max()
    if c < 0.8*min(left, right):
        return 'M'
    if row.argmax() in range(NX//2 - 2, NX//2 + 2) and c > max(row[:NX//4].mean(), row[-NX//4:].mean()):
        return 'gauss'
    return 'flat'


def bed_rows(solids, threshold=0.1):
    """The rows from the bottom up to the first whose median time-averaged solids fraction is at or below
    threshold: the bed and a jet's fountain, without the particles a jet throws against the lid (the
    outlet is a wall for particles, and the solver warns when they gather there)."""
    dilute = np.nonzero(np.median(solids, axis=1) <= threshold)[0]
    return int(dilute[0]) if dilute.size else solids.shape[0]


def row_at(theta, y, dy):
    """Row mean at height y, linear between the rows' centres (rows dy high)."""
    means = theta.mean(axis=1)
    return float(np.interp(y, (np.arange(NY) + 0.5)*dy, means))


def wall_to_core(theta, top):
    """The bed rows' mean Theta in the two columns next to each wall over that of the central ten."""
    bed = theta[:top]
    return float(np.concatenate([bed[:, :2], bed[:, -2:]], axis=1).mean()/bed[:, NX//2 - 5:NX//2 + 5].mean())


def series_measures(folder, t0, window):
    """massCentre, theta (flowStructure.dat) and dpRelativeStd (bedPressureDrop.dat) after t0, with the
    standard errors of window-long windows."""
    tableA1 = load_tableA1()
    pp = os.path.join(folder, 'postProcessing')
    f, dp = (tableA1.series(os.path.join(pp, n)) for n in ('flowStructure.dat', 'bedPressureDrop.dat'))

    def over(a, b):
        sf = (f['time'] >= a - 1e-9) & (f['time'] <= b + 1e-9)
        sp = (dp['time'] >= a - 1e-9) & (dp['time'] <= b + 1e-9)
        p = dp['pressureDrop'][sp]
        return {'massCentre': float(f['massCentre'][sf].mean()), 'theta': float(f['theta'][sf].mean()),
                'dpRelativeStd': float(p.std()/p.mean())}
    t1 = min(f['time'][-1], dp['time'][-1])
    whole = over(t0, t1)
    wins = [over(a, b) for a, b in windows(t0, t1, window)]
    return whole, {k: standard_error([w[k] for w in wins]) for k in whole}


def regime_measures(folder, window):
    """A regime cell's dp/W mean and standard deviation, mass centre and bubbles, with window errors."""
    import json
    t0 = averages_start(folder)
    tableA1 = load_tableA1()
    pp = os.path.join(folder, 'postProcessing')
    f, dp = (tableA1.series(os.path.join(pp, n)) for n in ('flowStructure.dat', 'bedPressureDrop.dat'))
    summary = json.load(open(os.path.join(pp, 'summary.json')))
    weight = summary['buoyantWeightPerArea']
    # the gas's own weight over the 80 cm column is in dp: 9 Pa at 1 bar, 189 Pa (0.2 W) at 21 bar
    head = summary['gasDensity']*9.81*0.80
    t1 = min(f['time'][-1], dp['time'][-1])
    if t1 <= t0 + window:
        return None

    def over(a, b):
        p = (dp['pressureDrop'][(dp['time'] >= a - 1e-9) & (dp['time'] <= b + 1e-9)] - head)/weight
        h = f['massCentre'][(f['time'] >= a - 1e-9) & (f['time'] <= b + 1e-9)]
        return {'dpOverWeight': float(p.mean()), 'dpStdOverWeight': float(p.std()), 'massCentre': float(h.mean()),
                'bubblesPerSnapshot': case_bubble_statistics(folder, a, NX, 80, 0.10, 0.80, t1=b)['bubblesPerSnapshot']}
    r = over(t0, t1)
    wins = [over(a, b) for a, b in windows(t0, t1, window)]
    err = {k: standard_error([w[k] for w in wins]) for k in r}
    r.update({k: v for k, v in case_bubble_statistics(folder, t0, NX, 80, 0.10, 0.80).items() if k != 'bubblesPerSnapshot'})
    r['window'] = f'{t0:g}-{t1:g}'
    return r, err, len(wins)


def ours(folder, window, name):
    t0 = averages_start(folder)
    dirs = [(t, d) for t, d in time_dirs(folder) if os.path.isfile(os.path.join(d, 'ThetaMean'))]
    if not dirs or dirs[-1][0] <= t0:
        return None
    t1, last = dirs[-1]
    width, height = GEOMETRY[name]
    dy = height/NY
    theta = grid(read_cell_field(os.path.join(last, 'ThetaMean')))
    solids = grid(read_cell_field(os.path.join(last, 'solidsFractionMean')))
    top = bed_rows(solids)
    bed = np.zeros(theta.shape, bool)
    bed[:top] = True
    r = {'window': f'{t0:g}-{t1:g}', 'thetaBedMean': float(theta[bed].mean()), 'thetaMax': float(theta[bed].max()),
         'bedTop': top*dy, 'thetaWallToCore': wall_to_core(theta, top), 'dy': dy}
    r['thetaMaxToBedMean'] = r['thetaMax']/r['thetaBedMean']
    r['rows'] = [(float((j + 0.5)*dy), shape(theta[j])) for j in range(0, top)]
    r['lateralShape'] = ' '.join(f'{y*100:.1f}:{s}' for y, s in r['rows'])
    r['profiles'] = theta
    r['thetaRatio625To375'] = row_at(theta, 0.0625, dy)/row_at(theta, 0.0375, dy)
    snaps = [row_at(grid(read_cell_field(os.path.join(d, 'Theta'))), 0.0625, dy)
             / max(row_at(grid(read_cell_field(os.path.join(d, 'Theta'))), 0.0375, dy), 1e-12)
             for t, d in time_dirs(folder) if t > t0 and os.path.isfile(os.path.join(d, 'Theta'))]
    r['snapshotRatios'] = snaps
    # window means from the running means: M(b)(b - t0) - M(a)(a - t0) over b - a
    wins, err = [], {}
    marks = [(t, d) for t, d in dirs if t > t0]
    prev_t, prev = t0, None
    for t, d in marks:
        if t - prev_t < window - 1e-9:
            continue
        m = grid(read_cell_field(os.path.join(d, 'ThetaMean')))
        w = (m*(t - t0) - (prev*(prev_t - t0) if prev is not None else 0))/(t - prev_t)
        wins.append({'thetaBedMean': float(w[bed].mean()), 'thetaMaxToBedMean': float(w[bed].max()/w[bed].mean()),
                     'thetaRatio625To375': row_at(w, 0.0625, dy)/row_at(w, 0.0375, dy),
                     'thetaWallToCore': wall_to_core(w, top)})
        prev_t, prev = t, m
    for k in ('thetaBedMean', 'thetaMaxToBedMean', 'thetaRatio625To375', 'thetaWallToCore'):
        err[k] = standard_error([w[k] for w in wins])
    err['thetaMax'] = float('nan')
    wr = case_wake_ratios(folder, t0, NX, NY, window)
    for k in ('thetaWakeToEmulsion', 'thetaRoofToEmulsion'):
        r[k], err[k] = wr[k]
    r['wakeSnapshots'] = f'{wr["snapshots"]} of {wr["of"]}'
    r.update(case_bubble_statistics(folder, t0, NX, NY, width, height))
    series, series_err = series_measures(folder, t0, window)
    r.update(series)
    err.update(series_err)
    return r, err, len(wins)


def check(st, cells):
    kind, m = st['kind'], st['measure']
    names = st['cell'].split(',')
    if any(n not in cells for n in names):
        return 'not run', ''
    if kind in ('above', 'below', 'range'):
        v, u = cells[names[0]][0][m], cells[names[0]][1][m]
        extra = f' ({cells[names[0]][0]["wakeSnapshots"]} snapshots with a bubble)' if m.startswith('thetaWake') \
            or m.startswith('thetaRoof') else ''
        return judge(kind, st['value'], v, u), f'{v:.3g} +- {u:.2g}{extra} against {kind} {st["value"]}'
    if kind == 'allRange':
        got = [(n, cells[n][0][m], cells[n][1][m]) for n in names]
        verdicts = [judge('range', st['value'], v, u) for _, v, u in got]
        verdict = 'holds' if all(v == 'holds' for v in verdicts) else 'differs'
        return verdict, ', '.join(f'{n} {v:.3g}' + (f' +- {u:.2g}' if np.isfinite(u) else '') for n, v, u in got)
    if kind == 'order':
        lo, hi = st['value'].split('<')
        (a, ua), (b, ub) = ((cells[n][0][m], cells[n][1][m]) for n in (lo, hi))
        u = float(np.hypot(ua, ub)) if np.isfinite(ua) and np.isfinite(ub) else 0.0
        verdict = 'holds' if b - a > 2*u else 'reversed' if b - a < -2*u else 'indistinguishable'
        return verdict, f'{lo} {a:.3g} +- {ua:.2g}, {hi} {b:.3g} +- {ub:.2g}'
    if kind == 'shapes':
        low, high = st['value'].split('<')
        rows = [s for _, s in cells[names[0]][0]['rows']]
        lower, upper = rows[:len(rows)//2], rows[len(rows)//2:]
        ok = lower.count(low) > lower.count(high) and upper.count(high) > upper.count(low)
        return ('holds' if ok else 'differs'), (f'lower half {lower.count(low)} {low}, {lower.count(high)} {high}; '
                                                 f'upper half {upper.count(high)} {high}, {upper.count(low)} {low} '
                                                 f'({cells[names[0]][0]["lateralShape"]})')
    if kind == 'snapshotRange':
        lo, hi = (float(x) for x in st['value'].split('..'))
        s = cells[names[0]][0]['snapshotRatios']
        if not s:
            return 'not run', 'no snapshots'
        inside = sum(lo <= x <= hi for x in s)
        shown = (f'time-averaged {cells[names[0]][0][m]:.3g}; {len(s)} snapshots: median {np.median(s):.3g}, '
                 f'90th percentile {np.percentile(s, 90):.3g}, max {max(s):.3g}, {inside} within {lo:g}-{hi:g}')
        return ('holds' if inside and np.median(s) > 1 else 'differs'), shown
    sys.exit(f'compare.py: thesis/chapter5.csv: unknown kind {kind}')


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--window', type=float, default=1.0)
    ap.add_argument('--out', default='jets')
    ap.add_argument('cases', nargs='*')
    a = ap.parse_args()
    cells = {}
    for arg in a.cases:
        name, folder = arg.split('=', 1) if '=' in arg else (os.path.basename(os.path.normpath(arg)), arg)
        if name not in CELLS and not REGIME.match(name):
            sys.exit(f'compare.py: {name}: a cell is one of {" ".join(CELLS)} or regime<p>bar-u<u>')
        got = regime_measures(folder, a.window) if REGIME.match(name) else ours(folder, a.window, name)
        if got is None:
            print(f'{name}: no time-averaged fields after the averages\' start in {folder} (not run far enough)')
            continue
        cells[name] = got
    if not cells:
        sys.exit('compare.py: no cell has results yet (./Allrun <cell> first)')
    grids = {k: v for k, v in cells.items() if not REGIME.match(k)}
    regimes = {k: v for k, v in cells.items() if REGIME.match(k)}
    md = ['# Bubble- and jet-induced granular temperature, gas density and regimes (thesis chapter 5)', '',
          f'Ours: the time-averaged fields at the end of each run; +- the standard error of {a.window:g}-s windows.']
    if grids:
        md += grid_tables(grids)
    if regimes:
        md += regime_table(regimes)
    md += ['', '## The thesis\'s statements', '', '| source | cell | measure | statement | ours | verdict |',
           '|---|---|---|---|---|---|']
    verdicts = []
    for st in csv.DictReader(l for l in open(os.path.join(here, 'thesis', 'chapter5.csv')) if not l.startswith('#')):
        v, shown = check(st, cells)
        verdicts.append({**st, 'verdict': v, 'ours': shown})
        md.append(f'| {st["source"]} | {st["cell"]} | {st["measure"]} | {st["kind"]} {st["value"]} | {shown} | {v} |')
    open(a.out + '.md', 'w').write('\n'.join(md) + '\n')
    write_csv(a.out + '-statements.csv', verdicts)
    if grids:
        figure(a.out + '.png', grids)
    if regimes:
        regime_figure(a.out + '-map.png', regimes)
    print('\n'.join(md))
    print(f'wrote {a.out}.md, {a.out}-statements.csv' + (f', {a.out}.png' if grids else '')
          + (f', {a.out}-map.png' if regimes else ''))


def grid_tables(cells):
    """The granular-temperature cells' measures, bubbles and lateral shapes, as markdown lines."""
    md = ['', '| cell | window (s) | bedTop (cm) | thetaBedMean ((m/s)^2) | thetaMax ((m/s)^2) | thetaMaxToBedMean '
          '| thetaRatio625To375 | thetaWakeToEmulsion | thetaRoofToEmulsion | thetaWallToCore | massCentre (cm) '
          '| theta ((m/s)^2) | dpRelativeStd |', '|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for name, (r, e, n) in cells.items():
        pm = lambda k, f=1.0: f'{r[k]*f:.3g} +- {e[k]*f:.2g}'  # noqa: E731
        md.append(f'| {name} | {r["window"]} ({n} windows) | {r["bedTop"]*100:.3g} | {pm("thetaBedMean")} | '
                  f'{r["thetaMax"]:.3g} | {pm("thetaMaxToBedMean")} | {pm("thetaRatio625To375")} | '
                  f'{pm("thetaWakeToEmulsion")} | {pm("thetaRoofToEmulsion")} | {pm("thetaWallToCore")} | '
                  f'{pm("massCentre", 100)} | {pm("theta")} | {pm("dpRelativeStd")} |')
    md += ['', '| cell | snapshots | bubbles per snapshot | diameter (cm) | rise velocity (m/s) | u_b/sqrt(g D_b) (rises) |',
           '|---|---|---|---|---|---|']
    md += [f'| {name} | {r["snapshots"]} | {r["bubblesPerSnapshot"]:.3g} | {r["bubbleDiameter"]*100:.3g} | '
           f'{r["bubbleRiseVelocity"]:.3g} | {r["bubbleRiseCoefficient"]:.3g} ({r["bubbleRises"]}) |'
           for name, (r, e, n) in cells.items()]
    md += ['', 'Lateral shapes, bottom to the bed top (height in cm: shape):', '']
    return md + [f'- {name}: {r["lateralShape"]}' for name, (r, e, n) in cells.items()]


def regime_key(name):
    """(p bar, u m/s, label): a regime cell's name, regime<p>bar-u<u>, with an optional -<label> (a
    variant of the same cell, e.g. -idealGas, drawn as its own series)."""
    p, u, label = REGIME.match(name).groups()
    return float(p), float(u), label or ''


def regime_table(cells):
    """Fig. 5.13's points: per pressure and velocity, dp/W, its fluctuation, the mass centre, bubbles."""
    md = ['', '## Regimes (Table 5.2, Fig. 5.13)', '',
          '| p (bar) | u (m/s) | variant | window (s) | dp/W | std(dp)/W | massCentre (cm) | bubbles per snapshot '
          '| diameter (cm) |', '|---|---|---|---|---|---|---|---|---|']
    for name in sorted(cells, key=regime_key):
        r, e, n = cells[name]
        p, u, label = regime_key(name)
        md.append(f'| {p:g} | {u:g} | {label or "-"} | {r["window"]} ({n} windows) | {r["dpOverWeight"]:.3g} +- '
                  f'{e["dpOverWeight"]:.2g} | {r["dpStdOverWeight"]:.3g} +- {e["dpStdOverWeight"]:.2g} | '
                  f'{r["massCentre"]*100:.3g} +- {e["massCentre"]*100:.2g} | {r["bubblesPerSnapshot"]:.3g} +- '
                  f'{e["bubblesPerSnapshot"]:.2g} | {r["bubbleDiameter"]*100:.3g} |')
    return md


def panels(n):
    """A figure of n panels side by side (matplotlib without a display) and its row of axes."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, n, figsize=(5*n, 4), squeeze=False)
    return fig, axes[0]


def regime_figure(path, cells):
    """Fig. 5.13's form: the bed pressure drop over the weight against u, its standard deviation as bars,
    one panel per pressure, one series per variant."""
    keys = {n: regime_key(n) for n in cells}
    pressures = sorted({p for p, _, _ in keys.values()})
    fig, axes = panels(len(pressures))
    for ax, p in zip(axes, pressures):
        for label in sorted({k[2] for k in keys.values() if k[0] == p}):
            names = sorted((n for n, k in keys.items() if k[0] == p and k[2] == label), key=keys.get)
            ax.errorbar([keys[n][1] for n in names], [cells[n][0]['dpOverWeight'] for n in names],
                        yerr=[cells[n][0]['dpStdOverWeight'] for n in names], fmt='o-', capsize=3,
                        label=f'{label.lstrip("-") or "as run"}: mean, +- std')
        ax.axhline(1.0, color='k', lw=0.8, ls='--', label='buoyant weight')
        ax.set_xlabel('superficial gas velocity (m/s)')
        ax.set_ylabel('(bed pressure drop - gas column) / buoyant weight')
        ax.set_title(f'{p:g} bar')
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def figure(path, cells):
    """Figures 5.8 and 5.10's form: the time-averaged lateral profiles at several heights, per cell."""
    fig, axes = panels(len(cells))
    for ax, (name, (r, e, n)) in zip(axes, cells.items()):
        theta = r['profiles']
        x = (np.arange(NX) + 0.5)*GEOMETRY[name][0]/NX*100
        for j in range(1, len(r['rows']), 4):
            ax.plot(x, theta[j], label=f'{(j + 0.5)*r["dy"]*100:.1f} cm ({r["rows"][j][1]})')
        ax.set_xlabel('x (cm)')
        ax.set_ylabel('ThetaMean ((m/s)^2)')
        ax.set_title(f'{name}, {r["window"]} s')
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == '__main__':
    main()

#!/usr/bin/python3
"""The drag-law study against the thesis's chapter 4: per cell (law x u/u_mf x collision set) the
chapter's measures with our uncertainty, and each statement of the chapter's text (thesis/chapter4.csv)
checked against our runs: holds, reversed, or indistinguishable within two standard errors.

Usage: compare.py [--from T0] [--to T1] [--window W] [--out PREFIX] CASE... ; a CASE is a run folder named
<law>-<k>umf-<set> (runs/KochHill-3umf-chi), or NAME=FOLDER, either with @T1 at its end for a window
start of its own. Measures over [T0, end] (T0 default 2 s):
  massCentre, massCentreStd   bed mass centre <h> (flowStructure.dat) and its standard deviation (m)
  pressureDrop, pressureDropStd   bed pressure drop (bedPressureDrop.dat) and its standard deviation (Pa)
  fr                          Table A1's Froude number (bin/tableA1)
  theta                       granular temperature (flowStructure.dat, (m/s)^2)
  pearsonGas                  Pearson r of a tracer's vertical gas-force acceleration (drag and
                              pressure gradient over mass, tracers.dat's gasAy) with its cell's void
                              fraction; the mean over the tracers (section 3.3 reports single particles)
  pearson, pearson50ms        the same with the tracer's whole acceleration (collisions included), its
                              velocity change over one sample interval and over 50 ms
The uncertainty is the standard error of the W-s window values (W default 1 s, longer than the pressure
signal's correlation time, about 0.3 s); for pearson the standard error over the tracers.
--with EARLIER.csv (repeatable): the cells of an earlier comparison's CSV join those run here (a cell
given both ways: the run's), so that cells run in different sessions make one table.
Writes PREFIX.md, PREFIX.csv and PREFIX.png (default dragLaws)."""
import argparse, csv, os, sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '..', 'common'))
from studyStats import write_csv, load_tableA1, standard_error, windows  # noqa: E402

tableA1 = load_tableA1()
LAWS = ['WenYu', 'DiFelice', 'ErgunWenYu', 'KochHill', 'Happel', 'ModifiedHappel']
SETS = ['alpha', 'chi']
MEASURES = [('massCentre', 'm'), ('massCentreStd', 'm'), ('pressureDrop', 'Pa'), ('pressureDropStd', 'Pa'),
            ('fr', '-'), ('theta', '(m/s)^2'), ('pearsonGas', '-'), ('pearson', '-'), ('pearson50ms', '-')]


def cell_of(arg):
    """CASE -> name, law, k (u/u_mf), set, folder, window start (None: --from's)."""
    arg, at, t0 = arg.rpartition('@') if '@' in arg else (arg, '', None)
    name, folder = arg.split('=', 1) if '=' in arg else (os.path.basename(os.path.normpath(arg)), arg)
    parts = name.split('-')
    if len(parts) != 3 or parts[0] not in LAWS or not parts[1].endswith('umf') or not parts[1][:-3].isdigit() \
            or parts[2] not in SETS:
        sys.exit(f'compare.py: {name}: a cell is named <law>-<k>umf-<set>, law one of {" ".join(LAWS)}, '
                 f'set one of {" ".join(SETS)}')
    return name, parts[0], int(parts[1][:-3]), parts[2], folder, float(t0) if t0 is not None else None


def pearson(tracers, t0, t1, lag_s):
    """Per tracer: r of the vertical acceleration with the cell void fraction. lag_s None: the gas-force
    acceleration gasAy of each row; else (v_y(t + lag) - v_y(t))/lag (lag 0: one sample interval) with
    the mean void fraction of the two samples."""
    out = []
    if lag_s is None and 'gasAy' not in tracers:
        return out
    for tid in np.unique(tracers['id']):
        sel = (tracers['id'] == tid) & (tracers['time'] >= t0 - 1e-9) & (tracers['time'] <= t1 + 1e-9)
        t, vy, eps = tracers['time'][sel], tracers['vy'][sel], tracers['voidFraction'][sel]
        if len(t) < 3:
            continue
        if lag_s is None:
            a, e = tracers['gasAy'][sel], eps
        else:
            lag = max(1, int(round(lag_s/np.median(np.diff(t))))) if lag_s else 1
            if len(t) <= lag + 2:
                continue
            a = (vy[lag:] - vy[:-lag])/(t[lag:] - t[:-lag])
            e = 0.5*(eps[lag:] + eps[:-lag])
        ok = np.isfinite(a) & np.isfinite(e)
        if ok.sum() > 2 and np.std(a[ok]) > 0 and np.std(e[ok]) > 0:
            out.append(float(np.corrcoef(a[ok], e[ok])[0, 1]))
    return out


def measures(e, f, dp, t0, t1, hmf):
    sel = lambda s: (s['time'] >= t0 - 1e-9) & (s['time'] <= t1 + 1e-9)  # noqa: E731
    a1 = tableA1.columns(e, f, t0, t1, hmf)
    h, p = f['massCentre'][sel(f)], dp['pressureDrop'][sel(dp)]
    if a1 is None or len(h) < 2 or len(p) < 2:
        return None
    return {'massCentre': h.mean(), 'massCentreStd': h.std(), 'pressureDrop': p.mean(),
            'pressureDropStd': p.std(), 'fr': a1['fr'], 'theta': f['theta'][sel(f)].mean()}


def ours(folder, t0, window, t_end=None):
    pp = os.path.join(folder, 'postProcessing')
    load = lambda n: tableA1.series(os.path.join(pp, n))  # noqa: E731
    e, f, dp = load('energyBudget.dat'), load('flowStructure.dat'), load('bedPressureDrop.dat')
    hmf = 0.06288
    summary = os.path.join(pp, 'summary.json')
    if os.path.isfile(summary):
        import json
        hmf = json.load(open(summary)).get('massCentreMf', hmf) or hmf
    t1 = min(e['time'][-1], f['time'][-1], dp['time'][-1], t_end if t_end is not None else float('inf'))
    whole = measures(e, f, dp, t0, t1, hmf)
    if whole is None:
        return None
    wins = [w for w in (measures(e, f, dp, s, s1, hmf) for s, s1 in windows(t0, t1, window)) if w]
    err = {k: standard_error([w[k] for w in wins]) for k in whole}
    tr = os.path.join(pp, 'tracers.dat')
    tracers = tableA1.series(tr) if os.path.isfile(tr) else None
    for key, lag in (('pearsonGas', None), ('pearson', 0), ('pearson50ms', 0.05)):
        r = pearson(tracers, t0, t1, lag) if tracers is not None else []
        whole[key] = float(np.mean(r)) if r else float('nan')
        err[key] = standard_error(r)
        whole[key + 'All'] = r
    whole['window'] = f'{t0:g}-{t1:g}'
    return whole, err, len(wins)


def thesis_statements():
    path = os.path.join(here, 'thesis', 'chapter4.csv')
    return list(csv.DictReader(l for l in open(path) if not l.startswith('#')))


def compare_pair(lo, hi):
    """'holds' when hi - lo exceeds two standard errors of the difference, 'reversed' below minus two."""
    d, u = hi[0] - lo[0], float(np.hypot(lo[1], hi[1]))
    if not np.isfinite(u) or u == 0:
        return 'holds' if d > 0 else 'reversed'
    return 'holds' if d > 2*u else 'reversed' if d < -2*u else 'indistinguishable'


def combine(verdicts):
    if not verdicts:
        return 'not run'
    if 'reversed' in verdicts:
        return 'reversed'
    return 'holds' if all(v == 'holds' for v in verdicts) else 'indistinguishable'


def check(st, cells):
    """One statement against cells {(law, k, set): (whole, err)}: (verdict, what was compared)."""
    m, kind = st['measure'], st['kind']
    sets = SETS if st['set'] == '*' else [st['set']]
    ks = sorted({k for _, k, _ in cells}) if st['umf'] == '*' else [int(st['umf'])]
    val = lambda law, k, s: (cells[(law, k, s)][0][m], cells[(law, k, s)][1][m])  # noqa: E731
    if kind == 'order':
        k, s = ks[0], sets[0]
        groups = [[x for x in g.split(',') if (x, k, s) in cells] for g in st['value'].split('<')]
        groups = [g for g in groups if g]
        vs = [compare_pair(val(a, k, s), val(b, k, s)) for g0, g1 in zip(groups, groups[1:]) for a in g0 for b in g1]
        shown = ' < '.join(','.join(f'{x} {val(x, k, s)[0]:.4g}' for x in g) for g in groups)
        return (combine(vs) if len(groups) > 1 else 'not run'), shown or 'no cell run'
    if kind == 'setOrder':
        lo, hi = st['value'].split('<')
        vs, shown = [], []
        for law, k in sorted({(law, k) for law, k, _ in cells}):
            if (law, k, lo) in cells and (law, k, hi) in cells and k in ks:
                vs.append(compare_pair(val(law, k, lo), val(law, k, hi)))
                shown.append(f'{law} {k}umf {val(law, k, lo)[0]:.4g} < {val(law, k, hi)[0]:.4g}: {vs[-1]}')
        return combine(vs), '; '.join(shown) or 'no pair run'
    if kind == 'range':
        lo, hi = (float(x) for x in st['value'].split('..'))
        key = (st['law'], ks[0], sets[0])
        if key not in cells:
            return 'not run', ''
        v, u = val(*key)
        inside = lo - 2*u <= v <= hi + 2*u
        per = ' '.join(f'{r:.3f}' for r in cells[key][0].get(m + 'All', [])) or "from an earlier comparison's CSV"
        other = ', '.join(f'{k} {cells[key][0][k]:.3f}' for k in ('pearsonGas', 'pearson', 'pearson50ms') if k != m)
        return ('holds' if inside else 'differs'), f'{v:.3f} +- {u:.2g} (tracers: {per}; {other}) against {lo:g} to {hi:g}'
    sys.exit(f'compare.py: thesis/chapter4.csv: unknown kind {kind}')


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--from', dest='t0', type=float, default=2.0)
    ap.add_argument('--window', type=float, default=1.0)
    ap.add_argument('--to', dest='t1', type=float, default=None, help='window end (default: each run\'s end)')
    ap.add_argument('--out', default='dragLaws')
    ap.add_argument('--with', dest='earlier', action='append', default=[],
                    help="an earlier comparison's CSV (PREFIX.csv), its cells joining these")
    ap.add_argument('cases', nargs='*')
    a = ap.parse_args()
    cells, rows = {}, []
    for arg in a.cases:
        name, law, k, cset, folder, t0 = cell_of(arg)
        got = ours(folder, a.t0 if t0 is None else t0, a.window, a.t1)
        if got is None:
            print(f'{name}: no rows after {a.t0 if t0 is None else t0} s in {folder} (not run far enough)')
            continue
        cells[(law, k, cset)] = got[:2]
        for key, unit in MEASURES:
            rows.append({'cell': name, 'law': law, 'umf': k, 'set': cset, 'measure': key, 'unit': unit,
                         'ours': got[0][key], 'uncertainty': got[1][key], 'window': got[0]['window'],
                         'windows': got[2], 'folder': folder})
    add_earlier(a.earlier, cells, rows)
    if not cells:
        sys.exit('compare.py: no cell has results yet (./Allrun <cell> first)')
    md = ['# Drag laws (thesis chapter 4)', '',
          f'Ours: mean over each cell\'s window (--from {a.t0:g} s unless a case sets its own), +- the standard '
          f'error of {a.window:g}-s windows (pearson: over the tracers).', '']
    for k in sorted({c[1] for c in cells}):
        for cset in SETS:
            here_cells = [law for law in LAWS if (law, k, cset) in cells]
            if not here_cells:
                continue
            md += [f'## {k} u_mf, {cset}', '', '| measure | ' + ' | '.join(here_cells) + ' |',
                   '|---|' + '---|'*len(here_cells)]
            for key, unit in MEASURES:
                md.append(f'| {key} ({unit}) | ' + ' | '.join(
                    f'{cells[(law, k, cset)][0][key]:.4g} +- {cells[(law, k, cset)][1][key]:.2g}' for law in here_cells) + ' |')
            md.append('| window (s) | ' + ' | '.join(cells[(law, k, cset)][0]['window'] for law in here_cells) + ' |')
            md.append('')
    md += ['## The thesis\'s statements', '', '| source | measure | set, u | statement | ours | verdict |',
           '|---|---|---|---|---|---|']
    verdicts = []
    for st in thesis_statements():
        v, shown = check(st, cells)
        verdicts.append({**st, 'verdict': v, 'ours': shown})
        md.append(f'| {st["source"]} | {st["measure"]} | {st["set"]}, {st["umf"]} u_mf | {st["kind"]} {st["value"]} '
                  f'| {shown} | {v} |')
    open(a.out + '.md', 'w').write('\n'.join(md) + '\n')
    write_csv(a.out + '.csv', rows)
    write_csv(a.out + '-statements.csv', verdicts)
    figure(a.out + '.png', cells)
    print('\n'.join(md))
    print(f'wrote {a.out}.md, {a.out}.csv, {a.out}-statements.csv, {a.out}.png')


def add_earlier(paths, cells, rows):
    """The cells of earlier comparisons' CSVs (rows as written by main) not among cells."""
    run_here = set(cells)
    for path in paths:
        for r in csv.DictReader(open(path)):
            key = (r['law'], int(r['umf']), r['set'])
            if key in run_here:
                continue
            values, errors = cells.setdefault(key, ({'window': r['window']}, {}))
            values[r['measure']] = float(r['ours'])
            errors[r['measure']] = float(r['uncertainty'])
            rows.append(r)


def figure(path, cells):
    """Figure 4.6/4.12's comparison as bars: each measure per law, one colour per (u, set)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    shown = ['massCentre', 'massCentreStd', 'pressureDropStd', 'fr', 'theta', 'pearsonGas']
    groups = sorted({(k, s) for _, k, s in cells})
    laws = [law for law in LAWS if any(c[0] == law for c in cells)]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7))
    width = 0.8/len(groups)
    for ax, key in zip(axes.flat, shown):
        for g, (k, s) in enumerate(groups):
            x = [i + (g - (len(groups) - 1)/2)*width for i, law in enumerate(laws) if (law, k, s) in cells]
            y = [cells[(law, k, s)][0][key] for law in laws if (law, k, s) in cells]
            u = [cells[(law, k, s)][1][key] for law in laws if (law, k, s) in cells]
            u = [x if np.isfinite(x) else 0.0 for x in u]       # one window or one tracer: no bar
            ax.bar(x, y, width, yerr=u, capsize=3, label=f'{k} u_mf, {s}')
        ax.set_xticks(range(len(laws)))
        ax.set_xticklabels(laws, rotation=30, fontsize=8)
        ax.set_title(key)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle('Drag laws (thesis chapter 4): this code, standard error of 1-s windows')
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == '__main__':
    main()

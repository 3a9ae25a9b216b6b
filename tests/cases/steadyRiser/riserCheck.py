#!/usr/bin/python3
"""The steady riser's checks (steadyRiser.sh): bookkeeping, outflow against inflow, Little's law.
Usage: riserCheck.py CASE T0 MASSFLUX WIDTH DEPTH"""
import glob, math, os, sys

import h5py
import numpy as np

case, t0, flux, width, depth = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
m = 2600*math.pi/6*(5e-4)**3
snaps = []
for f in sorted(glob.glob(os.path.join(case, 'postProcessing', 'particles', 'particles_*.h5'))):
    with h5py.File(f) as h:
        snaps.append((float(h.attrs['time']), set(int(i) for i in h['id'][:])))
snaps.sort(key=lambda s: s[0])
t = np.array([s[0] for s in snaps])
bad = []
initial = snaps[0][1]
born, died = {}, {}
for k, (tt, ids) in enumerate(snaps):
    for i in ids:
        born.setdefault(i, tt)
    if k:
        for i in snaps[k - 1][1] - ids:
            died[i] = tt
# bookkeeping: ids are consecutive from the initial ones, so fed = max id + 1 - initial count
for tt, ids in snaps:
    fed = (max(ids) + 1 - len(initial)) if ids else len(born) - len(initial)
    drained = sum(1 for i, d in died.items() if d <= tt)
    if len(ids) != len(initial) + fed - drained:
        bad.append(f'bookkeeping at {tt}: {len(ids)} present, {len(initial)} + {fed} - {drained}')
        break
steady = t >= t0 - 1e-9
T = t[steady][-1] - t[steady][0]
rate = flux*width*depth/m                                   # particles per second the feed is asked for
fed_w = sum(1 for i, b in born.items() if t[steady][0] < b <= t[steady][-1] and i not in initial)
out_w = sum(1 for i, d in died.items() if t[steady][0] < d <= t[steady][-1])
print(f'feed asked {rate:.1f}/s; over {t[steady][0]:g}-{t[steady][-1]:g} s fed {fed_w} ({fed_w/T:.1f}/s), drained {out_w}')
if abs(out_w - fed_w) > 3*math.sqrt(fed_w):
    bad.append(f'outflow {out_w} against inflow {fed_w} (3 sqrt(N) = {3*math.sqrt(fed_w):.0f})')
holdup = np.mean([len(ids) for tt, ids in snaps if tt >= t0 - 1e-9])
# residence of the particles fed and drained inside the window (both ends seen)
res = [died[i] - born[i] for i in died if i not in initial and born[i] > t[steady][0] and died[i] <= t[steady][-1]]
little = fed_w/T*np.mean(res)
print(f'hold-up {holdup:.1f} particles; feed rate x mean residence {fed_w/T:.1f}/s x {np.mean(res):.4f} s = {little:.1f}'
      f' ({len(res)} residences)')
if not len(res) > 50:
    bad.append(f'only {len(res)} residences in the window')
elif abs(holdup/little - 1) > 0.05:
    bad.append(f"Little's law: hold-up {holdup:.1f} against {little:.1f}")
print('FAIL: ' + '; '.join(bad) if bad else 'steady riser: bookkeeping exact, outflow = inflow, hold-up = rate x residence')
sys.exit(1 if bad else 0)

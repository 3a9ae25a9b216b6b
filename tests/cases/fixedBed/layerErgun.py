#!/usr/bin/python3
# layerErgun: a finished frozen-bed case's pressure drop layer by layer against Ergun, the half cells by inlet and outlet included.
"""Layer-by-layer check of a frozen bed (tests/cases/fixedBed) against Ergun (1952).

Usage: layerErgun.py [--half H] [--layer L] [--flux F] [--symmetry S] [--bed B] [--print-only]
(run in the finished case; it needs the last time folder's fields)

Reads the last time folder's p, alpha and U (ASCII, blockMesh's cell order: x fastest,
then y, then z), the grid and the gas from postProcessing/summary.json. For each cell
layer k the reference gradient G_k is Ergun's for the layer's cells in parallel (one
pressure gradient; the cells' superficial velocities, each from Ergun at its own void
fraction, average to the inlet's superficial velocity U) plus the gas's weight rho g.
Measured/reference, each within its relative tolerance:
  inlet half cell    p(inlet patch) - <p>_1          against G_1 dz/2                  (H)
  outlet half cell   <p>_N - p(outlet)                against G_N dz/2                  (H)
  layer k to k+1     <p>_k - <p>_k+1                  against (G_k + G_k+1) dz/2         (L)
  first layer        <eps U_z> at its centres         against U                          (F)
  inlet/outlet       the two half cells' ratios       against each other                 (S)
  whole bed          p(inlet) - p(outlet)             against sum G_k dz                 (B)
Defaults: H 0.25, L 0.06, F 0.05, S 0.03, B 0.05 (reasons in tests/CMakeLists.txt, where the
test calls it). Exit status 1 when one is off.
"""
import argparse
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
from caseCheck import ergun_gradient  # noqa: E402


def internal_field(path):
    text = open(path).read()
    m = re.search(r'internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(', text)
    if not m:
        m = re.search(r'internalField\s+uniform\s+([^;]+);', text)
        return None, m.group(1)
    n = int(m.group(2))
    body = text[m.end():]
    if m.group(1) == 'scalar':
        return [float(v) for v in body.split(None, n)[:n]], None
    vecs = re.findall(r'\(([^()]*)\)', body)[:n]
    return [[float(c) for c in v.split()] for v in vecs], None


def layer_gradient(eps_cells, U, d, rho, mu):
    """Ergun for cells in parallel: the gradient at which the cells' velocities average to U."""
    def velocity(eps, G):
        a = 1.75*(1 - eps)/eps**3*rho/d
        b = 150*(1 - eps)**2/eps**3*mu/d**2
        return (-b + math.sqrt(b*b + 4*a*G))/(2*a)
    lo, hi = 0.0, 1.0
    while sum(velocity(e, hi) for e in eps_cells)/len(eps_cells) < U:
        hi *= 2
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if sum(velocity(e, mid) for e in eps_cells)/len(eps_cells) < U:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def main():
    ap = argparse.ArgumentParser()
    for name, default in (('half', 0.25), ('layer', 0.06), ('flux', 0.05), ('symmetry', 0.03), ('bed', 0.05)):
        ap.add_argument('--' + name, type=float, default=default)
    ap.add_argument('--print-only', action='store_true')
    a = ap.parse_args()
    s = json.load(open('postProcessing/summary.json'))
    times = [t for t in os.listdir('.') if re.fullmatch(r'[0-9.e+-]+', t) and t != '0' and os.path.isdir(t)]
    last = max(times, key=float)
    p, _ = internal_field(os.path.join(last, 'p'))
    alpha, _ = internal_field(os.path.join(last, 'alpha'))
    Uc, _ = internal_field(os.path.join(last, 'U'))
    nx, ny, nz = int(s['gridCellsX']), int(s['gridCellsY']), int(s['gridCellsZ'])
    dz = (s['domainMaxZ'] - s['domainMinZ'])/nz
    U, d, rho, mu = s['superficialVelocity'], s['particleDiameter'], s['gasDensity'], s['gasViscosity']
    g = 9.81
    n = nx*ny
    layers = [range(k*n, (k + 1)*n) for k in range(nz)]
    pm = [sum(p[i] for i in L)/n for L in layers]
    G = [layer_gradient([alpha[i] for i in L], U, d, rho, mu) + rho*g for L in layers]
    # p is relative to operatingPressure, the outlet fixed at 0
    p_out = 0.0
    p_in = s['inletPressureAbsolute'] - s['outletPressureAbsolute']
    half_in = (p_in - pm[0])/(G[0]*dz/2)
    half_out = (pm[-1] - p_out)/(G[-1]*dz/2)
    checks = [('inlet half cell', p_in - pm[0], G[0]*dz/2, a.half)]
    for k in range(nz - 1):
        checks.append(('layer %d-%d' % (k + 1, k + 2), pm[k] - pm[k + 1], (G[k] + G[k + 1])*dz/2, a.layer))
    checks.append(('outlet half cell', pm[-1] - p_out, G[-1]*dz/2, a.half))
    checks.append(('first layer eps U_z', sum(alpha[i]*Uc[i][2] for i in layers[0])/n, U, a.flux))
    checks.append(('inlet/outlet half', half_in, half_out, a.symmetry))
    checks.append(('whole bed', p_in - p_out, sum(G)*dz, a.bed))
    bad = 0
    for name, got, ref, tol in checks:
        ok = abs(got/ref - 1) <= tol
        bad += not ok
        print('%-20s %10.5g  reference %10.5g  ratio %.4f (tolerance %g) %s'
              % (name, got, ref, got/ref, tol, '' if ok else 'FAIL'))
    sys.exit(0 if a.print_only else (1 if bad else 0))


if __name__ == '__main__':
    main()

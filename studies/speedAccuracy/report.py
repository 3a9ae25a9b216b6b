#!/usr/bin/python3
"""Markdown tables of the speed-accuracy study's JSON (run.py's speedAccuracy.json): one row per point,
its cost, and its error +- uncertainty on each measure; an error beyond two uncertainties is marked **.

Usage: report.py JSON [JSON ...]    (the bubbling bed's points get one column per measure)
"""
import json
import math
import sys


def cell(e, u, absolute=False):
    if e is None or not math.isfinite(e):
        return 'n/a'
    s = f'{e:.3f} +- {u:.3f}' if absolute else f'{100*e:+.1f} +- {100*u:.1f}%'
    return f'**{s}**' if abs(e) > 2*u else s


def main():
    for path in sys.argv[1:]:
        d = json.load(open(path))
        bed = [p for p in d['points'] if p['scene'] == 'bubblingBed']
        other = [p for p in d['points'] if p['scene'] != 'bubblingBed']
        if other:
            print('| scene | choice | CPU s per simulated s | error | uncertainty | status |')
            print('|---|---|---|---|---|---|')
            for p in other:
                ran = p['status'] == 'ran'
                print(f"| {p['scene']} | {p['choice']} | {p['cost']:.3g} | {p['error']:+.4f} | {p['uncertainty']:.2g} | ran |"
                      if ran else f"| {p['scene']} | {p['choice']} | | | | {p['status']}: {p['message'][:140]} |")
        if bed:
            measures = next(iter(p['errors'] for p in bed if p.get('errors')), {})
            print('| choice | CPU s per simulated s | ' + ' | '.join(measures) + ' |')
            print('|---|---|' + '---|'*len(measures))
            for p in bed:
                if p['status'] != 'ran':
                    print(f"| {p['choice']} | {p['status']}: {p['message'][:150]} |" + ' |'*len(measures))
                    continue
                print(f"| {p['choice']} | {p['cost']:.4g} | "
                      + ' | '.join(cell(*p['errors'][m], absolute=(m == 'voidProfile')) for m in measures) + ' |')
            if d.get('bedWindowFloor'):
                print('\nWindow floor (scatter of a 2.5-s window of the exact model, relative): '
                      + ', '.join(f'{m} {v:.3f}' for m, v in d['bedWindowFloor'].items()))


if __name__ == '__main__':
    main()

#!/usr/bin/python3
"""particleModel auto's table (studies/speedAccuracy/modelChoices.csv) from the study's points.

Usage: table.py [--out CSV] JSON [JSON ...]   (speedAccuracy.json files of run.py; later files replace
the scenes of earlier ones). One row per choice that particleModel auto may apply (the particle model,
softSphereCoeffs, MINCO, the TC model, the neighbour-list skin: the numerics and the particle model,
never the material, the gas options or DT), on the scenes auto places cases on, with its cost and the smallest accuracy it meets on its scene:
the largest |error| against the exact hard-sphere model at the same settings (the scene's 'hardSphere'
point) over the scene's measures, counting only errors beyond two standard errors (an error within
them is indistinguishable from the exact model's and counts 0). dpmLib compiles the file in
(dpmLib/src/models/CMakeLists.txt); rebuild after writing it.
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import bubblingBed  # noqa: E402
from run import CHOICES, SCENES  # noqa: E402

# what particleModel auto may set (dpmLib's applyChoice), and the scenes it places a case on
AUTO_KEYS = re.compile(r'^(particleModel|softSphereCoeffs|collision\.minco|collision\.tcModel|neighbourList\.skin)$')
AUTO_SCENES = ('enskogGas', 'haffCooling', 'settlingBed', 'bubblingBed')


def flat_entries(choice, impact):
    """The choice's entries as dotted keys (a sub-dictionary's entries under its name)."""
    out = []
    for k, v in CHOICES[choice].items():
        v = v.replace('IMPACT', str(impact))
        if v.strip().startswith('{'):
            for kk, vv in re.findall(r'(\w+)\s+([^;\s]+)\s*;', v):
                out.append((f'{k}.{kk}', vv))
        else:
            out.append((k, v))
    return out


def applicable(choice):
    return all(AUTO_KEYS.match(k) for k in CHOICES[choice])


def required(errors):
    """The smallest accuracy an error list [(error, uncertainty)] meets."""
    return max([abs(e) if abs(e) > 2*(u if math.isfinite(u) else 0) else 0.0 for e, u in errors] or [0.0])


def scene_rows(points, scene, floor, exact_long=None):
    ran = {p['choice']: p for p in points if p['scene'] == scene and p['status'] == 'ran'}
    exact = ran.get('hardSphere')
    if exact is None:
        return []
    rows = []
    measured = lambda p: {k: (np.asarray(v[0]), np.asarray(v[1])) for k, v in p['measures'].items()}  # noqa: E731
    for choice, p in ran.items():
        if not applicable(choice):
            continue
        if scene == 'bubblingBed':
            # against the exact model's long run (three windows) where there is one
            ref, n = ({k: (np.asarray(v[0]), np.asarray(v[1])) for k, v in exact_long.items()}, 3) if exact_long \
                else (measured(exact), 1)
            errs = list(bubblingBed.errors(measured(p), ref, floor, n).values())
        else:
            errs = [(p['error'] - exact['error'], math.hypot(p['uncertainty'], exact['uncertainty']))]
        entries = [('particleModel', 'softSphere' if choice.startswith('softSphere') else 'hardSphere')]
        entries += [e for e in flat_entries(choice, SCENES[scene]['impact']) if e[0] != 'particleModel']
        rows.append((scene, choice, p['cost'], required(errs), ';'.join(f'{k}={v}' for k, v in entries)))
    return sorted(rows, key=lambda r: r[2])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', default=os.path.join(here, 'modelChoices.csv'))
    ap.add_argument('json', nargs='+')
    a = ap.parse_args()
    scenes, commits = {}, []
    for path in a.json:
        d = json.load(open(path))
        commits.append(d.get('commit', '?'))
        for scene in {p['scene'] for p in d['points']} & set(AUTO_SCENES):
            scenes[scene] = scene_rows(d['points'], scene, d.get('bedWindowFloor') or {}, d.get('bedExactLong'))
    with open(a.out, 'w') as fh:
        fh.write('# particleModel auto: measured choices per reference scene (studies/speedAccuracy/table.py from '
                 + ', '.join(os.path.relpath(p, os.path.dirname(os.path.abspath(a.out))) for p in a.json)
                 + f'; commits {", ".join(commits)})\n# cost: CPU s per simulated s (one thread); requiredAccuracy: the largest '
                 'error against the exact model beyond two standard errors\nscene,choice,cost,requiredAccuracy,entries\n')
        for scene in SCENES:
            for r in scenes.get(scene, []):
                fh.write(f'{r[0]},{r[1]},{r[2]:.4g},{r[3]:.4g},{r[4]}\n')
    print(open(a.out).read())


if __name__ == '__main__':
    main()

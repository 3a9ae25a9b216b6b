#!/usr/bin/python3
"""The stability map (issue 13): for each method, a plane of its settings, each point run and marked by
what the code itself reported: ran (and passed the scene's physics checks), stopped with a message, or
a silent bad result (ran to the end, but a physics check failed: a defect to fix with a clear stop).

Usage: stability.py [--quick] [--planes a,b] [--jobs N] [--out DIR]
Planes:
  softSphere   the settling bed (tutorials/settlingBed, 0.3 s) with soft spheres: stepsPerContact (the
               sub-step over the contact time, inverted) x maxOverlap at 0.6 m/s (the stiffness);
               checks: the energy budget closes within 5% (the integrator's error) and the bed packs as
               a bed (solids area fraction of the mass-centre height 0.75-0.907)
  hardSphere   the settling bed with hard spheres: restitution e x MINCO (the impact speed below which
               a collision is elastic), where inelastic collapse stops a run; checks: the budget
               closes to 1e-9, the bed packs
  gas          the bubbling bed (tutorials/bubblingBed from the fill, 0.05 s; quick 0.01 s): DT x cell
               size (10 x 20 to 80 x 160 cells), against the gas Courant number u DT/dx and the cell-to-particle ratio; checks:
               the momentum exchange stays exact (1e-10) and the pressure drop is finite, positive and
               below 5 buoyant weights (the fill starts as a fixed bed at 3 u_mf, about 2-3 weights)
Writes DIR/stabilityMap.json, .csv and .png.
"""
import argparse, csv, json, math, os, shutil, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from run import failure_message, foam_set, repo  # noqa: E402

P = 'constant/dpmProperties'


def plane_points(plane, quick):
    """[(x, y, tutorial, edits, endTime, solver)] of a plane."""
    pts = []
    if plane == 'softSphere':
        for n in ([2, 20] if quick else [1, 2, 5, 10, 20, 50]):
            for ov in ([0.04] if quick else [0.0025, 0.01, 0.04, 0.1, 0.2]):
                pts.append((n, ov, 'settlingBed', {'particleModel': 'softSphere', 'softSphereCoeffs': '{}',
                            'softSphereCoeffs.maxOverlap': str(ov), 'softSphereCoeffs.impactVelocity': '0.6',
                            'softSphereCoeffs.stepsPerContact': str(n)}, 0.1 if quick else 0.3))
    elif plane == 'hardSphere':
        for e in ([0.5, 0.9] if quick else [0.3, 0.5, 0.7, 0.8, 0.9, 0.97]):
            for minco in ([0, 1e-4] if quick else [0, 1e-5, 1e-4, 1e-3]):
                pts.append((e, minco, 'settlingBed', {'collision.particleParticle.e': str(e),
                            'collision.particleWall.e': str(e), 'collision.minco': str(minco)}, 0.1 if quick else 0.3))
    elif plane == 'gas':
        for dt in ([1e-4, 1e-3] if quick else [1e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2]):
            for nx in ([20] if quick else [10, 20, 40, 80]):
                pts.append((dt, 0.2/nx, 'bubblingBed', {'system/controlDict:deltaT': str(dt),
                            'cells': f'({nx} {2*nx} 1)',
                            'diagnostics.particleOutput': 'no', 'diagnostics.cloud': 'no'}, 0.01 if quick else 0.05))
    return [p + ('foamRun',) for p in pts]


def checks(plane, s):
    """The scene's physics checks on a finished run's summary: the first that fails, or ''."""
    if plane in ('softSphere', 'hardSphere'):
        d, L = 1e-3, 0.0205                                # tutorials/settlingBed: 1 mm disks, 2.05 cm box
        phi = s['nParticles']*math.pi/4*d*d/(L*2*s['bedMassCentre'])
        closure = s['energy_maxClosureError']
        limit = 0.05 if plane == 'softSphere' else 1e-9
        if not math.isfinite(closure) or closure > limit:
            return f'energy budget closes only to {closure:.3g} (> {limit:g})'
        if not 0.75 <= phi <= math.pi/(2*math.sqrt(3)) + 1e-9:
            return f'the bed packs to a solids fraction {phi:.3f} (not 0.75-0.907)'
        return ''
    err, ratio = s['maxMomentumExchangeRelativeError'], s['pressureDropLast']/s['buoyantWeightPerArea']
    if not math.isfinite(err) or err > 1e-10:
        return f'momentum exchange off by {err:.3g}'
    if not (math.isfinite(ratio) and 0 < ratio < 5):
        return f'pressure drop {ratio:.3g} of the weight'
    return ''


def warning_of(case):
    """The first warning the run's log gives (OpenFOAM's 'FOAM Warning' blocks; the one about PWD, of the
    environment, left out), or ''."""
    lines = open(os.path.join(case, 'log.foamRun')).read().splitlines()
    for i, line in enumerate(lines):
        if 'FOAM Warning' in line:
            body = [l.strip() for l in lines[i + 1:i + 8] if l.strip() and not l.strip().startswith(('From ', 'in file'))]
            if body and 'PWD is not the cwd' not in body[0]:
                return body[0]
    return ''


def run_one(plane, point, work, quick, reuse=False):
    x, y, tutorial, edits, end, solver = point
    case = os.path.join(work, f'{plane}-{x:g}-{y:g}')
    log = os.path.join(case, 'log.foamRun')
    if reuse and os.path.isfile(log) and (os.path.isfile(os.path.join(case, 'postProcessing', 'summary.json'))
                                         or 'FOAM FATAL' in open(log).read()):
        return classify(plane, x, y, edits, end, case, 0 if 'FOAM FATAL' not in open(log).read() else 1)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(repo, 'tutorials', tutorial), case)
    for k, v in edits.items():
        if k == 'cells':                                    # blockMeshDict's block, as text (it holds $W)
            bm = os.path.join(case, 'system', 'blockMeshDict')
            text = open(bm).read().replace('(20 40 1)', v)
            open(bm, 'w').write(text)
        else:
            foam_set(case, k, v)
    foam_set(case, 'endTime', str(end), 'system/controlDict')
    if tutorial == 'bubblingBed':
        foam_set(case, 'writeInterval', str(end), 'system/controlDict')
        foam_set(case, 'coupling.statisticsStartTime', '0')
        subprocess.run(['blockMesh'], cwd=case, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(case, 'log.foamRun'), 'w') as log:
        try:
            rc = subprocess.run([solver], cwd=case, stdout=log, stderr=subprocess.STDOUT, timeout=600 if quick else 1800,
                                env=dict(os.environ, OMP_NUM_THREADS='1')).returncode
        except subprocess.TimeoutExpired:
            rc = None
    return classify(plane, x, y, edits, end, case, rc)


def classify(plane, x, y, edits, end, case, rc):
    """What the code reported: stopped (its message), silent (a check failed, or killed without a
    message), warned (ran, checks pass, with the log's first warning), ran."""
    out = dict(plane=plane, x=x, y=y, edits=edits, endTime=end, exitCode=rc)
    if rc is None:
        return dict(out, status='silent', message='no message: killed after the wall-time limit')
    if rc != 0:
        return dict(out, status='stopped', message=failure_message(case, rc))
    s = json.load(open(os.path.join(case, 'postProcessing', 'summary.json')))
    bad = checks(plane, s)
    out['cost'] = s.get('cpuTime', s['wallTime'])/s['simulatedTime']
    if plane == 'gas':
        out['courant'] = 0.9*x/y/0.4                        # the inflow's interstitial u (eps 0.4) DT/dx
    if bad:
        return dict(out, status='silent', message=bad)
    warned = warning_of(case)
    return dict(out, status='warned' if warned else 'ran', message=warned)


AXES = {'softSphere': ('stepsPerContact (sub-steps per contact time)', 'maxOverlap at 0.6 m/s (softer up)'),
        'hardSphere': ('restitution e', 'MINCO (m/s; 0 drawn at the bottom)'),
        'gas': ('DT (s)', 'vertical cell size (m; the bed 10 x 40 cm, cells 1:2)')}


def figure(path, points):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    planes = [p for p in AXES if any(q['plane'] == p for q in points)]
    fig, axes = plt.subplots(1, len(planes), figsize=(6.5*len(planes), 6.5), squeeze=False)
    style = {'ran': ('o', 'tab:green'), 'warned': ('^', 'tab:olive'), 'stopped': ('s', 'tab:orange'),
             'silent': ('X', 'tab:red')}
    for ax, plane in zip(axes[0], planes):
        pts = [q for q in points if q['plane'] == plane]
        for st, (m, c) in style.items():
            sel = [q for q in pts if q['status'] == st]
            ax.scatter([q['x'] for q in sel], [q['y'] if q['y'] > 0 else 3e-6 for q in sel], marker=m, c=c, s=70,
                       label={'ran': 'ran, checks pass', 'warned': 'ran with a warning', 'stopped': 'clear stop',
                              'silent': 'silent bad result'}[st])
        codes = {}                                          # each message once, by letter, under the panel
        for q in pts:
            at = (q['x'], q['y'] if q['y'] > 0 else 3e-6)
            if q['message']:
                key = q['message'][:32]                     # one letter per kind of message
                code = codes.setdefault(key, (chr(ord('A') + len(codes)), q['message']))[0]
                ax.annotate(code, at, fontsize=7, xytext=(-9, -10), textcoords='offset points')
            if q['status'] in ('ran', 'warned'):           # what it cost: CPU s per simulated s
                ax.annotate(f"{q['cost']:.3g}", at, fontsize=6, xytext=(4, 3), textcoords='offset points')
        ax.text(0, -0.16, '\n'.join(f'{c}: {m[:95]}' for c, m in codes.values()), transform=ax.transAxes, fontsize=5.5,
                va='top', wrap=True)
        ax.set_xscale('log' if plane != 'hardSphere' else 'linear')
        ax.set_yscale('log')
        ax.set_xlabel(AXES[plane][0])
        ax.set_ylabel(AXES[plane][1])
        ax.set_title(f'{plane} (numbers: CPU s per simulated s)', fontsize=9)
        ax.legend(fontsize=7)
    fig.subplots_adjust(bottom=0.33, wspace=0.3)
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--planes', default=','.join(AXES))
    ap.add_argument('--jobs', type=int, default=1)
    ap.add_argument('--out', default=here)
    ap.add_argument('--merge', action='store_true', help="keep OUT/stabilityMap.json's points of the other planes")
    ap.add_argument('--reuse', action='store_true', help='classify the finished runs in OUT/stabilityRuns again')
    a = ap.parse_args()
    planes = a.planes.split(',')
    bad = [p for p in planes if p not in AXES]
    if bad:
        sys.exit(f'stability.py: unknown planes {bad}; valid: {list(AXES)}')
    work = os.path.join(a.out, 'stabilityRuns')
    os.makedirs(work, exist_ok=True)
    todo = [(pl, pt) for pl in planes for pt in plane_points(pl, a.quick)]
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        points = list(pool.map(lambda t: run_one(t[0], t[1], work, a.quick, a.reuse), todo))
    commit = subprocess.run(['git', '-C', repo, 'rev-parse', '--short', 'HEAD'], capture_output=True,
                            text=True).stdout.strip()
    for q in points:
        made = os.path.join(work, f"{q['plane']}-{q['x']:g}-{q['y']:g}", 'commit')   # the build that ran it
        q['commit'] = open(made).read().strip() if os.path.isfile(made) else commit
        if not os.path.isfile(made) and not a.reuse:
            open(made, 'w').write(commit + '\n')
    old = os.path.join(a.out, 'stabilityMap.json')
    if a.merge and os.path.isfile(old):
        points = [q for q in json.load(open(old))['points'] if q['plane'] not in planes] + points
    for q in points:
        print(f"{q['plane']:10s} {q['x']:<8g} {q['y']:<8g} {q['status']:8s} {q['message'][:110]}")
    json.dump({'quick': a.quick, 'commit': commit, 'points': points}, open(os.path.join(a.out, 'stabilityMap.json'), 'w'),
              indent=1)
    with open(os.path.join(a.out, 'stabilityMap.csv'), 'w', newline='') as fh:
        w = csv.writer(fh)
        w.writerow(['plane', 'x', 'y', 'status', 'message', 'wallSecondsPerSimulatedSecond', 'commit'])
        for q in points:
            w.writerow([q['plane'], q['x'], q['y'], q['status'], q['message'], q.get('cost', ''), q.get('commit', commit)])
    figure(os.path.join(a.out, 'stabilityMap.png'), points)
    print('wrote', os.path.join(a.out, 'stabilityMap.{json,csv,png}'))


if __name__ == '__main__':
    main()

#!/usr/bin/python3
"""Speed against accuracy (issue 13), particle-only scenes: every scene x model choice run as a copy
of a tutorial with foamRun, its cost (wall s per simulated s, summary.json) against its error on a
known answer, and what the code reported when a choice failed.

Usage: run.py [--quick] [--scenes a,b] [--choices x,y] [--out DIR]
Writes DIR/speedAccuracy.json and .csv (every point with its settings, the command and the commit)
and DIR/speedAccuracy.png (per scene: wall s per simulated s against |error|, log axes, error bars,
the Pareto front). --quick: short runs (the harness end to end in about a minute; the numbers are
then only a smoke check). Scenes and their references:
  enskogGas     the granularGas tutorial (elastic disks, phi 0.5): collision frequency per particle
                against Enskog's with Henderson's contact value, omega = 2 n d g(phi) sqrt(pi T),
                g = (1 - 7 phi/16)/(1 - phi)^2; uncertainty 1/sqrt(collisions)
  haffCooling   the same gas with e = 0.9 to t = tau (T = T0/4): the granular temperature at the end
                against Haff's law T = T0/(1 + t/tau)^2, 1/tau = (1 - e^2) omega0/(2 D) (dpmLib's
                kinetic-theory test; later the gas clusters and the law fails)
  settlingBed   the settlingBed tutorial: the resting bed's mass centre against the exact hard-sphere
                run of the same fill (the first choice, hardSphere)
"""
import argparse, csv, json, math, os, shutil, subprocess, sys, time

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.dirname(os.path.dirname(here))
P = 'constant/dpmProperties'

# scene: tutorial, end time (full, quick), edits, soft-sphere impact velocity (m/s) for maxOverlap
SCENES = {
    'enskogGas': dict(tutorial='granularGas', end=(0.2, 0.02), edits={}, impact=0.3),
    # to T0/4 (t = tau = 0.03 s at e = 0.9), where dpmLib's Haff test holds the law to 3%
    'haffCooling': dict(tutorial='granularGas', end=(0.03, 0.01),
                        edits={'collision.particleParticle.e': '0.9', 'collision.particleWall.e': '0.9'},
                        impact=0.3),
    'settlingBed': dict(tutorial='settlingBed', end=(0.3, 0.1), edits={}, impact=0.6),
}
# choice: dpmProperties edits (IMPACT: the scene's impact velocity)
SOFT = 'softSphere'
CHOICES = {
    'hardSphere': {},
    'hardSphere tc 1e-5': {'collision.tcModel': '{ contactDuration 1e-5; }'},
    'hardSphere tc 1e-4': {'collision.tcModel': '{ contactDuration 1e-4; }'},
    'hardSphere minco 1e-3': {'collision.minco': '1e-3'},
    'softSphere 4%': {'particleModel': SOFT, 'softSphereCoeffs': '{ maxOverlap 0.04; impactVelocity IMPACT; }'},
    'softSphere 1%': {'particleModel': SOFT, 'softSphereCoeffs': '{ maxOverlap 0.01; impactVelocity IMPACT; }'},
    'softSphere 0.25%': {'particleModel': SOFT, 'softSphereCoeffs': '{ maxOverlap 0.0025; impactVelocity IMPACT; }'},
}


def foam_set(case, entry, value, file=P):
    subprocess.run(['foamDictionary', '-entry', entry, '-set', value, file], cwd=case, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def run_point(scene, choice, quick, work):
    sc = SCENES[scene]
    case = os.path.join(work, f'{scene}-{choice.replace(" ", "_").replace("%", "pc")}')
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(repo, 'tutorials', sc['tutorial']), case)
    edits = dict(sc['edits'])
    edits.update({k: v.replace('IMPACT', str(sc['impact'])) for k, v in CHOICES[choice].items()})
    for k, v in edits.items():
        foam_set(case, k, v)
    end = sc['end'][1 if quick else 0]
    foam_set(case, 'endTime', str(end), 'system/controlDict')
    t0 = time.time()
    with open(os.path.join(case, 'log.foamRun'), 'w') as log:
        rc = subprocess.run(['foamRun'], cwd=case, stdout=log, stderr=subprocess.STDOUT,
                            env=dict(os.environ, OMP_NUM_THREADS='1')).returncode
    point = dict(scene=scene, choice=choice, edits=edits, endTime=end, exitCode=rc, seconds=time.time() - t0,
                 command=f'cp -r tutorials/{sc["tutorial"]} case; ' + '; '.join(
                     f'foamDictionary -entry {k} -set "{v}" {P}' for k, v in edits.items())
                 + f'; foamDictionary -entry endTime -set {end} system/controlDict; foamRun')
    if rc != 0:
        lines = open(os.path.join(case, 'log.foamRun')).read().splitlines()
        msg = next((l for i, l in enumerate(lines) if i > 0 and 'FOAM FATAL' in lines[i - 1]), '') or \
              next((l for l in lines if 'rror' in l), 'exit code %d' % rc)
        point.update(status='stopped', message=msg.strip().strip('"'))
        return point
    s = json.load(open(os.path.join(case, 'postProcessing', 'summary.json')))
    point.update(status='ran', summary={k: s[k] for k in s if not isinstance(s[k], (dict, list))},
                 cost=s['wallTime']/s['simulatedTime'])
    return point


def enskog(s, domain_area, d):
    N = s['nParticles']
    phi = N*math.pi*d*d/4/domain_area
    n = N/domain_area
    g = (1 - 7*phi/16)/(1 - phi)**2
    return lambda T: 2*n*d*g*math.sqrt(math.pi*T)


def error_of(point, reference):
    """The point's error on its scene's known answer, and its statistical uncertainty."""
    s = point['summary']
    if point['scene'] in ('enskogGas', 'haffCooling'):
        omega = enskog(s, 0.05*0.05, 1e-3)           # the granularGas tutorial's box and disks
        T0 = s['granularTemperatureStart']
        if point['scene'] == 'enskogGas':
            ref = omega(T0)
            return s['collisionFrequencyPerParticle']/ref - 1, 1/math.sqrt(max(s['particleParticleCollisions'], 1))
        e = float(point['edits']['collision.particleParticle.e'])
        tau = 2*2/((1 - e*e)*omega(T0))
        T_haff = T0/(1 + s['simulatedTime']/tau)**2
        return s['granularTemperatureEnd']/T_haff - 1, 1/math.sqrt(max(s['particleParticleCollisions'], 1))
    if reference is None:
        return float('nan'), float('nan')
    return s['massCentreMean']/reference['summary']['massCentreMean'] - 1, 0.0


def pareto(points):
    """Points not beaten in both cost and |error| by another."""
    front = []
    for p in points:
        if not any(q['cost'] <= p['cost'] and abs(q['error']) <= abs(p['error']) and q is not p
                   and (q['cost'] < p['cost'] or abs(q['error']) < abs(p['error'])) for q in points):
            front.append(p)
    return sorted(front, key=lambda p: p['cost'])


def figure(path, points):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    scenes = [s for s in SCENES if any(p['scene'] == s for p in points)]
    fig, axes = plt.subplots(1, len(scenes), figsize=(5.2*len(scenes), 4.4), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        ran = [p for p in points if p['scene'] == scene and p['status'] == 'ran' and not math.isnan(p['error'])]
        floor = 1e-6
        for p in ran:
            x = max(abs(p['error']), floor)
            ax.errorbar(x, p['cost'], xerr=[[min(p['uncertainty'], x - floor*0.5)], [p['uncertainty']]],
                        fmt='o', capsize=3, color='tab:red' if 'soft' in p['choice'] else 'tab:blue')
            ax.annotate(p['choice'], (x, p['cost']), fontsize=7, xytext=(3, 3), textcoords='offset points')
        front = pareto(ran)
        if len(front) > 1:
            ax.plot([max(abs(p['error']), floor) for p in front], [p['cost'] for p in front], 'k--', lw=0.8,
                    label='Pareto front')
            ax.legend(fontsize=7)
        for p in points:
            if p['scene'] == scene and p['status'] != 'ran':
                ax.text(0.02, 0.02, f"{p['choice']}: stopped", transform=ax.transAxes, fontsize=7, color='tab:gray')
        ax.set_xscale('log')
        ax.set_yscale('log')
        ax.set_xlabel('|error| (relative)')
        ax.set_ylabel('wall s per simulated s')
        ax.set_title(scene)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--scenes', default=','.join(SCENES))
    ap.add_argument('--choices', default=','.join(CHOICES))
    ap.add_argument('--out', default=here)
    ap.add_argument('--work', default=None, help='where the cases run (default OUT/runs)')
    a = ap.parse_args()
    scenes, choices = a.scenes.split(','), a.choices.split(',')
    for x, table in ((scenes, SCENES), (choices, CHOICES)):
        bad = [k for k in x if k not in table]
        if bad:
            sys.exit(f'run.py: unknown {bad}; valid: {list(table)}')
    work = a.work or os.path.join(a.out, 'runs')
    os.makedirs(work, exist_ok=True)
    commit = subprocess.run(['git', '-C', repo, 'rev-parse', '--short', 'HEAD'], capture_output=True,
                            text=True).stdout.strip()
    points = []
    for scene in scenes:
        reference = None
        for choice in choices:
            p = run_point(scene, choice, a.quick, work)
            if p['status'] == 'ran':
                if scene == 'settlingBed' and choice == 'hardSphere':
                    reference = p
                p['error'], p['uncertainty'] = error_of(p, reference)
            p['commit'] = commit
            points.append(p)
            print(f"{scene:12s} {choice:22s} " + (f"{p['cost']:10.4g} wall s/s  error {p['error']:+.4g} +- {p['uncertainty']:.2g}"
                  if p['status'] == 'ran' else f"stopped: {p['message'][:90]}"), flush=True)
    json.dump({'quick': a.quick, 'commit': commit, 'points': points}, open(os.path.join(a.out, 'speedAccuracy.json'), 'w'),
              indent=1)
    with open(os.path.join(a.out, 'speedAccuracy.csv'), 'w', newline='') as fh:
        w = csv.writer(fh)
        w.writerow(['scene', 'choice', 'status', 'wallSecondsPerSimulatedSecond', 'error', 'uncertainty', 'message',
                    'commit', 'command'])
        for p in points:
            w.writerow([p['scene'], p['choice'], p['status'], p.get('cost', ''), p.get('error', ''),
                        p.get('uncertainty', ''), p.get('message', ''), commit, p['command']])
    figure(os.path.join(a.out, 'speedAccuracy.png'), points)
    print('wrote', ', '.join(os.path.join(a.out, f) for f in ('speedAccuracy.json', 'speedAccuracy.csv', 'speedAccuracy.png')))


if __name__ == '__main__':
    main()

#!/usr/bin/python3
"""Speed against accuracy (issue 13): every scene x model choice run as a copy of a tutorial (or a test
case) with foamRun, its cost (CPU s per simulated s on one thread: the log's ExecutionTime, the wall
time of a quiet core; the wall time beside it) against its error on a known answer, and what the code
reported when a choice failed.

Usage: run.py [--quick] [--scenes a,b] [--choices x,y] [--out DIR]
Writes DIR/speedAccuracy.json and .csv (every point with its settings, the command and the commit)
and DIR/speedAccuracy.png (per scene: CPU s per simulated s against |error|, log axes, error bars,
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
  terminalVelocity  tests/cases/terminalVelocity (hardSphereFoam, one 100 um sphere in still air, 0.25 s):
                its slip against the Schiller-Naumann terminal velocity (eq. 2.37); uncertainty 5e-5 (the
                approach exp(-t/tau) after 10 tau)
  fixedBed      tests/cases/fixedBed (hardSphereFoam, a frozen random bed at 1 bar, 0.05 s): the pressure
                drop against Ergun's for its cell layers in series (bedPressureDrop.dat's ergunFixedBed);
                uncertainty 1e-4 (steady)
  bubblingBed   Table 3.1's base case (hardSphereFoam) continued from its developed state at 2 s with
                each choice to 5 s, measured over 2.5-5 s in 0.5-s windows (bubblingBed.py: pressure
                drop, its fluctuation and frequency, bed height, granular temperature, E_kin/E_tot,
                void-fraction profile, bubble size and rise) against the exact model at DT 5e-5
A choice's entries are dpmProperties entries, or FILE:entry for another file of the case. A point that
runs past its scene's wall-time limit is killed and reported as a stall without a message (a defect).
"""
import argparse, csv, json, math, os, shutil, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor

import bubblingBed

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.dirname(os.path.dirname(here))
P = 'constant/dpmProperties'

# scene: tutorial, end time (full, quick), edits, soft-sphere impact velocity (m/s) for maxOverlap, the
# choices run by default and the reference choice (scenes without a known answer), the wall-time limit
# of a point (s, full run)
PARTICLE_ONLY = ['hardSphere', 'hardSphere tc 1e-5', 'hardSphere tc 1e-4', 'hardSphere minco 1e-3', 'softSphere 4%',
                 'softSphere 1%', 'softSphere 0.25%']
BED_CHOICES = ['hardSphere DT 5e-5', 'hardSphere', 'hardSphere DT 2e-4', 'hardSphere tc 1e-5', 'hardSphere minco 1e-3',
               'hardSphere skin 1', 'frictionless (no rotation)', 'softSphere 4%', 'softSphere 4% at 1.5 m/s', 'cell momentum', 'virtualDepth',
               'idealGas density']
SCENES = {
    'enskogGas': dict(tutorial='granularGas', end=(0.2, 0.02), edits={}, impact=0.3),
    # to T0/4 (t = tau = 0.03 s at e = 0.9), where dpmLib's Haff test holds the law to 3%
    'haffCooling': dict(tutorial='granularGas', end=(0.03, 0.01),
                        edits={'collision.particleParticle.e': '0.9', 'collision.particleWall.e': '0.9'},
                        impact=0.3),
    'settlingBed': dict(tutorial='settlingBed', end=(0.3, 0.1), edits={}, impact=0.6, reference='hardSphere'),
    # from developed/2; the particle snapshots and the cloud are not needed (alpha every 0.025 s is)
    'terminalVelocity': dict(tutorial='../tests/cases/terminalVelocity', end=(0.25, 0.05), edits={}, impact=0.6,
                             mesh=True, application='hardSphereFoam', choices=['hardSphere', 'face momentum', 'hardSphere DT 1e-3', 'hardSphere DT 5e-3']),
    'fixedBed': dict(tutorial='../tests/cases/fixedBed', end=(0.05, 0.01), edits={}, impact=0.6, mesh=True,
                     application='hardSphereFoam',
                     cells='(4 4 8)', choices=['hardSphere', 'coarse grid']),
    'bubblingBed': dict(tutorial='bubblingBed', developed=True, end=(5.0, 2.1), statistics=(2.5, 2.05),
                        edits={'diagnostics.particleOutput': 'no', 'diagnostics.cloud': 'no'}, impact=0.6,
                        choices=BED_CHOICES, reference='hardSphere DT 5e-5', limit=5400),
}
for _sc in SCENES.values():
    _sc.setdefault('choices', PARTICLE_ONLY)
    _sc.setdefault('limit', 1800)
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
    # the bubbling bed's impacts reach 1.6 m/s: at the scene's 0.6 m/s 4% overlap grows past 10%
    'softSphere 4% at 1.5 m/s': {'particleModel': SOFT, 'softSphereCoeffs': '{ maxOverlap 0.04; impactVelocity 1.5; }'},
    'hardSphere DT 5e-5': {'system/controlDict:deltaT': '5e-5'},
    'hardSphere DT 2e-4': {'system/controlDict:deltaT': '2e-4'},
    'hardSphere skin 1': {'neighbourList.skin': '1'},
    'hardSphere DT 1e-3': {'system/controlDict:deltaT': '1e-3'},
    'hardSphere DT 5e-3': {'system/controlDict:deltaT': '5e-3'},
    'face momentum': {'system/fvSolution:PIMPLE.faceMomentum': 'yes'},
    'coarse grid': {'cells': '(2 2 4)'},                # blockMeshDict's block: cells of twice the size
    'frictionless (no rotation)': {'collision.particleParticle.mu': '0', 'collision.particleWall.mu': '0'},
    'cell momentum': {'system/fvSolution:PIMPLE.faceMomentum': 'no'},
    'virtualDepth': {'coupling.voidFraction2D': 'virtualDepth'},
    'idealGas density': {'constant/gasProperties:densityModel': 'idealGas'},
}


def foam_set(case, entry, value, file=P):
    """Set entry (FILE:entry for another file than dpmProperties) to value, adding it if absent."""
    if ':' in entry:
        file, entry = entry.split(':', 1)
    for op in ('-set', '-add'):
        if subprocess.run(['foamDictionary', '-entry', entry, op, value, file], cwd=case,
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
            return
    raise RuntimeError(f'foamDictionary could not set {entry} in {case}/{file}')


def prepare(case, sc, quick, edits):
    """A scene that starts from the tutorial's developed state: copy it, continue from it, statistics and
    averages from the scene's start, a write every 0.025 s (the bubbles' tracking); blockMesh (after a
    choice's cells, blockMeshDict's block as text) for every scene with a gas."""
    if 'cells' in edits:
        bm = os.path.join(case, 'system', 'blockMeshDict')
        text = open(bm).read().replace(sc['cells'], edits['cells'])
        open(bm, 'w').write(text)
    if sc.get('mesh'):
        subprocess.run(['blockMesh'], cwd=case, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if not sc.get('developed'):
        return
    src = os.path.join(case, 'developed')
    state = sorted(d for d in os.listdir(src) if d[0].isdigit())[0]
    shutil.copytree(os.path.join(src, state), os.path.join(case, state))
    t_stat = str(sc['statistics'][1 if quick else 0])
    foam_set(case, 'startFrom', 'latestTime', 'system/controlDict')
    foam_set(case, 'writeInterval', '0.025', 'system/controlDict')
    foam_set(case, 'functions.average.timeStart', t_stat, 'system/controlDict')
    foam_set(case, 'coupling.statisticsStartTime', t_stat)
    subprocess.run(['blockMesh'], cwd=case, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def command_of(sc, edits, end):
    start = (f'cp -r tutorials/{sc["tutorial"]} case; cp -r case/developed/2 case/; foamDictionary -entry startFrom '
             f'-set latestTime system/controlDict; blockMesh; ' if sc.get('developed') else
             f'cp -r tutorials/{sc["tutorial"]} case; ')
    return start + '; '.join(set_command(k, v) for k, v in edits.items()) + \
        f'; foamDictionary -entry endTime -set {end} system/controlDict; foamRun'


def set_command(k, v):
    if k == 'cells':
        return f'(system/blockMeshDict: the block\'s cells {v}; blockMesh)'
    file, entry = k.split(':', 1) if ':' in k else (P, k)
    return f'foamDictionary -entry {entry} -set "{v}" {file}'


def run_timed(command, case, limit):
    """Run command in case (log.foamRun, one thread): (exit code or None past limit s, its CPU seconds,
    user + system, from the child's own resource usage: exact for each of several runs at once, start-up
    included; the cost is the summary's cpuTime, the stepping's, where there is one)."""
    import threading
    with open(os.path.join(case, 'log.foamRun'), 'w') as log:
        p = subprocess.Popen(command, cwd=case, stdout=log, stderr=subprocess.STDOUT,
                             env=dict(os.environ, OMP_NUM_THREADS='1'))
        timer = threading.Timer(limit, p.kill)
        timer.start()
        _, status, usage = os.wait4(p.pid, 0)
        late = not timer.is_alive()
        timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)
    return (None if late else p.returncode), usage.ru_utime + usage.ru_stime


def cpu_seconds(case):
    """The run's CPU time: the file cpuSeconds run_timed left, else the log's last ExecutionTime (0.01 s
    steps; one thread: the wall time of a quiet core, and unlike the wall time not inflated when more
    runs than cores share the machine)."""
    if os.path.isfile(os.path.join(case, 'cpuSeconds')):
        return float(open(os.path.join(case, 'cpuSeconds')).read())
    last = None
    with open(os.path.join(case, 'log.foamRun')) as fh:
        for line in fh:
            if line.startswith('ExecutionTime'):
                last = line
    return float(last.split()[2]) if last else float('nan')


def finished(case):
    """A case that an earlier study run completed (its log ends with End and its summary exists)."""
    log = os.path.join(case, 'log.foamRun')
    return os.path.isfile(os.path.join(case, 'postProcessing', 'summary.json')) and os.path.isfile(log) and \
        open(log).read().rstrip().endswith('End')


def failure_message(case, rc):
    """The message a stopped run's log gives (the line after FOAM FATAL, or the first error line)."""
    lines = open(os.path.join(case, 'log.foamRun')).read().splitlines()
    msg = next((l for i, l in enumerate(lines) if i > 0 and 'FOAM FATAL' in lines[i - 1]), '') or \
        next((l for l in lines if 'rror' in l), 'exit code %d' % rc)
    return msg.strip().strip('"')


def case_name(choice):
    """A folder name for a choice: spaces to _, % to pc, / to per, no parentheses."""
    return choice.replace(' ', '_').replace('%', 'pc').replace('/', 'per').replace('(', '').replace(')', '')


def run_point(scene, choice, quick, work, reuse=False):
    sc = SCENES[scene]
    case = os.path.join(work, f'{scene}-{case_name(choice)}')
    edits = dict(sc['edits'])
    edits.update({k: v.replace('IMPACT', str(sc['impact'])) for k, v in CHOICES[choice].items()})
    end = sc['end'][1 if quick else 0]
    if reuse and finished(case):
        s = json.load(open(os.path.join(case, 'postProcessing', 'summary.json')))
        return dict(scene=scene, choice=choice, edits=edits, endTime=end, exitCode=0, seconds=s['wallTime'],
                    case=case, command=command_of(sc, edits, end), status='ran', reused=True,
                    summary={k: s[k] for k in s if not isinstance(s[k], (dict, list))},
                    cost=s.get('cpuTime', cpu_seconds(case))/s['simulatedTime'],
                    wallCost=s['wallTime']/s['simulatedTime'])
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(repo, 'tutorials', sc['tutorial']), case)
    prepare(case, sc, quick, edits)
    for k, v in edits.items():
        if k != 'cells':
            foam_set(case, k, v)
    foam_set(case, 'endTime', str(end), 'system/controlDict')
    limit = sc['limit'] if not quick else 600
    t0 = time.time()
    rc, cpu = run_timed([sc.get('application', 'foamRun')], case, limit)
    open(os.path.join(case, 'cpuSeconds'), 'w').write(f'{cpu!r}\n')
    point = dict(scene=scene, choice=choice, edits=edits, endTime=end, exitCode=rc, seconds=time.time() - t0,
                 case=case, command=command_of(sc, edits, end))
    if rc is None:
        last = [l for l in open(os.path.join(case, 'log.foamRun')).read().splitlines() if l.startswith('Time =')]
        point.update(status='stalled', exitCode=-1, message=f'no message: killed after {limit} wall s, at '
                     + (last[-1] if last else 'the start'))
        return point
    if rc != 0:
        point.update(status='stopped', message=failure_message(case, rc))
        return point
    s = json.load(open(os.path.join(case, 'postProcessing', 'summary.json')))
    point.update(status='ran', summary={k: s[k] for k in s if not isinstance(s[k], (dict, list))},
                 cost=s.get('cpuTime', cpu)/s['simulatedTime'], wallCost=s['wallTime']/s['simulatedTime'])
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
    if point['scene'] == 'terminalVelocity':
        return s['meanSlipVelocityZ']/s['terminalVelocity'] - 1, 5e-5
    if point['scene'] == 'fixedBed':
        from bubblingBed import load_tableA1
        dp = load_tableA1().series(os.path.join(point['case'], 'postProcessing', 'bedPressureDrop.dat'))
        return dp['pressureDrop'][-1]/dp['ergunFixedBed'][-1] - 1, 1e-4
    if reference is None:
        return float('nan'), float('nan')
    return s['massCentreMean']/reference['summary']['massCentreMean'] - 1, 0.0


SCENE_MEASURE = {'enskogGas': 'collisionFrequency', 'haffCooling': 'granularTemperature', 'settlingBed': 'massCentre',
                 'terminalVelocity': 'slipVelocity', 'fixedBed': 'pressureDrop'}


def pareto(points):
    """Points (dicts with cost and error) not beaten in both cost and |error| by another."""
    front = []
    for p in points:
        if not any(q['cost'] <= p['cost'] and abs(q['error']) <= abs(p['error']) and q is not p
                   and (q['cost'] < p['cost'] or abs(q['error']) < abs(p['error'])) for q in points):
            front.append(p)
    return sorted(front, key=lambda p: p['cost'])


def panel(ax, rows, stopped, title, xlabel='|error| (relative)', floor=1e-6):
    """One chart: rows of dict(choice, cost, error, uncertainty), log axes, error bars, the Pareto front,
    and the choices that did not run named in grey. Errors below floor are drawn at it; a hollow marker
    is an error within two uncertainties (indistinguishable from the reference)."""
    rows = [r for r in rows if not math.isnan(r['error'])]
    for r in rows:
        x = max(abs(r['error']), floor)
        u = r['uncertainty'] if not math.isnan(r['uncertainty']) else 0.0
        color = 'tab:red' if 'soft' in r['choice'] else 'tab:blue'
        ax.errorbar(x, r['cost'], xerr=[[min(u, x - floor*0.5)], [u]], fmt='o', capsize=3, color=color,
                    mfc=color if abs(r['error']) > 2*u else 'white')
        ax.annotate(r['choice'], (x, r['cost']), fontsize=6, xytext=(3, 3), textcoords='offset points')
    front = pareto(rows)
    if len(front) > 1:
        ax.plot([max(abs(r['error']), floor) for r in front], [r['cost'] for r in front], 'k--', lw=0.8,
                label='Pareto front')
        ax.legend(fontsize=7)
    for k, (choice, status) in enumerate(stopped):
        ax.text(0.02, 0.02 + 0.05*k, f'{choice}: {status}', transform=ax.transAxes, fontsize=6, color='tab:gray')
    ax.set_xscale('log')
    ax.set_yscale('log')
    from matplotlib.ticker import NullFormatter
    ax.xaxis.set_minor_formatter(NullFormatter())       # a narrow decade: the labels would overlap
    ax.set_xlabel(xlabel)
    ax.set_ylabel('CPU s per simulated s (one thread)')
    ax.set_title(title, fontsize=9)


def figure(path, points):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    scenes = [s for s in SCENES if s != 'bubblingBed' and any(p['scene'] == s for p in points)]
    if not scenes:
        return
    cols = min(3, len(scenes))
    rows = (len(scenes) + cols - 1)//cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.2*cols, 4.4*rows), squeeze=False)
    for ax in axes.flat[len(scenes):]:
        ax.axis('off')
    for ax, scene in zip(axes.flat, scenes):
        panel(ax, [p for p in points if p['scene'] == scene and p['status'] == 'ran'],
              [(p['choice'], p['status']) for p in points if p['scene'] == scene and p['status'] != 'ran'], scene)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def bed_figure(path, points):
    """The bubbling bed: one panel per measure."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    bed = [p for p in points if p['scene'] == 'bubblingBed']
    ran = [p for p in bed if p['status'] == 'ran' and p.get('errors')]
    if not ran:
        return
    fig, axes = plt.subplots(3, 3, figsize=(15, 13))
    for ax, m in zip(axes.flat, bubblingBed.MEASURES):
        rows = [dict(choice=p['choice'], cost=p['cost'], error=p['errors'][m][0], uncertainty=p['errors'][m][1])
                for p in ran]
        panel(ax, rows, [(p['choice'], p['status']) for p in bed if p['status'] != 'ran'], f'bubblingBed: {m}',
              'RMS difference of void fraction' if m in bubblingBed.ABSOLUTE else '|error| (relative)', floor=1e-3)
    ref = next((p for p in bed if p['choice'] == SCENES['bubblingBed']['reference']), {})
    fig.suptitle(f'bubbling bed (Table 3.1), 2.5-5 s from the developed state, measures against '
                 f'{SCENES["bubblingBed"]["reference"]} (mean of {ref.get("referenceWindows", 1)} 2.5-s windows); '
                 'hollow: within two uncertainties', fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def long_windows(work, choice, ran, quick):
    """The measures of the three 2.5-s windows (2.5-5, 5-7.5, 7.5-10 s) of a choice's point continued to
    10 s, if it was (cp -r WORK/bubblingBed-<choice> WORK/bubblingBed-<choice>_long; endTime 10;
    foamRun there), else None."""
    long = os.path.join(work, f'bubblingBed-{case_name(choice)}_long')
    p = next((q for q in ran if q['choice'] == choice), None)
    if quick or p is None or not os.path.isdir(os.path.join(long, '10')):       # not run to 10 s (yet)
        return None
    w = p['summary']['buoyantWeightPerArea']
    return [bubblingBed.measures(long, a, a + 2.5, 0.5, w) for a in (2.5, 5.0, 7.5)]


def bed_errors(points, quick, work):
    """The bubbling bed's measures of every point that ran, and their errors against the reference's."""
    sc = SCENES['bubblingBed']
    t0, t1 = sc['statistics'][1 if quick else 0], sc['end'][1 if quick else 0]
    width = 0.5 if not quick else 0.025
    ran = [p for p in points if p['scene'] == 'bubblingBed' and p['status'] == 'ran']
    for p in ran:
        m = bubblingBed.measures(p['case'], t0, t1, width, p['summary']['buoyantWeightPerArea'])
        p['measures'] = {k: bubblingBed.scalar(v) for k, v in m.items()}
        p['_m'] = m
    ref = next((p for p in ran if p['choice'] == sc['reference']), None)
    exact = long_windows(work, 'hardSphere', ran, quick)
    floor = bubblingBed.window_floor(exact) if exact else {}
    # the long reference: the mean of its three windows, +- their scatter over sqrt(3)
    long_ref = long_windows(work, sc['reference'], ran, quick)
    reference = bubblingBed.window_mean(long_ref) if long_ref else (ref['_m'] if ref else None)
    if ref is not None:
        ref['referenceWindows'] = len(long_ref) if long_ref else 1
    for p in ran:
        if reference is None:
            p['errors'] = {}
            p['error'] = p['uncertainty'] = float('nan')
            continue
        p['errors'] = {k: list(v) for k, v in bubblingBed.errors(p['_m'], reference, floor,
                                                                 len(long_ref) if long_ref else 1).items()}
        p['error'], p['uncertainty'] = p['errors']['dpStd']      # the headline of the common chart
    for p in ran:
        del p['_m']
    exact_mean = {k: bubblingBed.scalar(v) for k, v in bubblingBed.window_mean(exact).items()} if exact else {}
    return floor, exact_mean


def write_tables(out, points, commit, quick, floor, exact_mean):
    json.dump({'quick': quick, 'commit': commit, 'bedWindowFloor': floor, 'bedExactLong': exact_mean, 'points': points},
              open(os.path.join(out, 'speedAccuracy.json'), 'w'), indent=1)
    with open(os.path.join(out, 'speedAccuracy.csv'), 'w', newline='') as fh:
        w = csv.writer(fh)
        w.writerow(['scene', 'measure', 'choice', 'status', 'cpuSecondsPerSimulatedSecond', 'wallSecondsPerSimulatedSecond',
                    'error', 'uncertainty', 'message', 'commit', 'command'])
        for p in points:
            rows = sorted(p['errors'].items()) if p.get('errors') else [(SCENE_MEASURE.get(p['scene'], ''),
                                                                         (p.get('error', ''), p.get('uncertainty', '')))]
            for measure, (e, u) in rows:
                w.writerow([p['scene'], measure, p['choice'], p['status'], p.get('cost', ''), p.get('wallCost', ''), e, u,
                            p.get('message', ''), commit, p['command']])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--scenes', default=','.join(s for s in SCENES if s != 'bubblingBed'),
                    help='default: the particle-only scenes (bubblingBed takes hours)')
    ap.add_argument('--choices', default=None, help="default: each scene's own list")
    ap.add_argument('--jobs', type=int, default=1, help='points run at once (each on one thread)')
    ap.add_argument('--reuse', action='store_true', help='keep the points an earlier run finished in --work')
    ap.add_argument('--out', default=here)
    ap.add_argument('--work', default=None, help='where the cases run (default OUT/runs)')
    a = ap.parse_args()
    scenes = a.scenes.split(',')
    bad = [k for k in scenes if k not in SCENES] + [k for k in (a.choices or '').split(',') if k and k not in CHOICES]
    if bad:
        sys.exit(f'run.py: unknown {bad}; valid scenes: {list(SCENES)}; valid choices: {list(CHOICES)}')
    work = a.work or os.path.join(a.out, 'runs')
    os.makedirs(work, exist_ok=True)
    os.makedirs(a.out, exist_ok=True)
    commit = subprocess.run(['git', '-C', repo, 'rev-parse', '--short', 'HEAD'], capture_output=True,
                            text=True).stdout.strip()
    todo = [(scene, choice) for scene in scenes
            for choice in (a.choices.split(',') if a.choices else SCENES[scene]['choices'])]

    def one(sc_ch):
        p = run_point(*sc_ch, a.quick, work, a.reuse)
        print(f"{p['scene']:12s} {p['choice']:26s} " + (f"{p['cost']:10.4g} CPU s/s" if p['status'] == 'ran' else
              f"{p['status']}: {p['message'][:90]}"), flush=True)
        return p
    with ThreadPoolExecutor(max_workers=max(a.jobs, 1)) as pool:
        points = list(pool.map(one, todo))
    for scene in scenes:
        if scene == 'bubblingBed':
            continue
        ref = next((p for p in points if p['scene'] == scene and p['choice'] == SCENES[scene].get('reference')
                    and p['status'] == 'ran'), None)
        for p in points:
            if p['scene'] == scene and p['status'] == 'ran':
                p['error'], p['uncertainty'] = error_of(p, ref)
    floor, exact_mean = bed_errors(points, a.quick, work) if 'bubblingBed' in scenes else ({}, {})
    for p in points:
        p['commit'] = commit
        if p['status'] == 'ran':
            print(f"{p['scene']:12s} {p['choice']:26s} {p['cost']:10.4g} CPU s/s  error {p['error']:+.4g} +- "
                  f"{p['uncertainty']:.2g}")
    write_tables(a.out, points, commit, a.quick, floor, exact_mean)
    figure(os.path.join(a.out, 'speedAccuracy.png'), points)
    if 'bubblingBed' in scenes:
        bed_figure(os.path.join(a.out, 'speedAccuracyBubblingBed.png'), points)
    print('wrote', ', '.join(os.path.join(a.out, f) for f in ('speedAccuracy.json', 'speedAccuracy.csv', 'speedAccuracy.png')))


if __name__ == '__main__':
    main()

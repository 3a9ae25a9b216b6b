#!/usr/bin/python3
"""OpenFOAM's own DPMFoam (soft spheres, Hertz contacts) on the bubbling bed, the peer case of
../shared/peers/dpmfoam-bed2D: its cost per simulated second over a few steps, for the bed's chart (it
reaches about 0.015 s of the bed in 10 minutes, far from any measure of the bubbling bed: no error).

Usage: peers.py [--steps N] [--out DIR] [--peer PATH]
Copies the peer case, makes its packing (the peer's tools/makePackedBed.py, seed 1), runs DPMFoam for
N flow steps of 1e-4 s (default 12) and writes DIR/peers.json: the CPU seconds per simulated second
over the steps after the first two (start-up left out; the log's ExecutionTime, CPU s), the median and the range of the per-step times.
"""
import argparse, json, os, re, shutil, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.dirname(os.path.dirname(here))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--steps', type=int, default=12)
    ap.add_argument('--out', default=here)
    ap.add_argument('--peer', default=os.path.join(repo, '..', 'shared', 'peers', 'dpmfoam-bed2D'))
    a = ap.parse_args()
    if not os.path.isdir(a.peer):
        sys.exit(f'peers.py: no peer case at {a.peer}')
    case = os.path.join(a.out, 'peerRuns', 'dpmfoam-bed2D')
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(a.peer, case)
    subprocess.run(['/usr/bin/python3', 'tools/makePackedBed.py', '16000', '0.949e-3', '0.10', '0.949e-3', '0.02', '1',
                    'constant/kinematicCloudPositions'], cwd=case, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(['blockMesh'], cwd=case, check=True, stdout=subprocess.DEVNULL)
    dt = 1e-4
    subprocess.run(['foamDictionary', '-entry', 'endTime', '-set', f'{a.steps*dt:g}', 'system/controlDict'], cwd=case,
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(case, 'log.DPMFoam'), 'w') as log:
        rc = subprocess.run(['DPMFoam'], cwd=case, stdout=log, stderr=subprocess.STDOUT,
                            env=dict(os.environ, OMP_NUM_THREADS='1')).returncode
    clock = [float(x) for x in re.findall(r'^ExecutionTime = ([0-9.eE+-]+) s', open(os.path.join(case, 'log.DPMFoam')).read(),
                                          re.M)]
    steps = [b - c for c, b in zip(clock[2:], clock[3:])]
    if rc != 0 or len(steps) < 3:
        sys.exit(f'peers.py: DPMFoam stopped (exit {rc}, {len(clock)} steps timed): see {case}/log.DPMFoam')
    steps.sort()
    cost = (clock[-1] - clock[2])/((len(clock) - 3)*dt)
    load = os.getloadavg()[0]
    out = {'peer': 'DPMFoam (OpenFOAM v1912), ../shared/peers/dpmfoam-bed2D', 'steps': len(steps),
           'cpuSecondsPerSimulatedSecond': cost, 'stepMedian': steps[len(steps)//2], 'stepMin': steps[0],
           'stepMax': steps[-1], 'loadAverage': load,
           'command': f'studies/speedAccuracy/peers.py --steps {a.steps}'}
    json.dump(out, open(os.path.join(a.out, 'peers.json'), 'w'), indent=1)
    print(json.dumps(out, indent=1))


if __name__ == '__main__':
    main()

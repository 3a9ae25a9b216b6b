#!/usr/bin/python3
"""The 1-hour soak's figure (docs/user/faults.md): resident memory over wall time, and the
energy budget's closure error over simulated time. Run in docs/soak: ./plotSoak.py."""
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

rss = [l.split() for l in open("rss.dat") if not l.startswith("e")]
clo = [l.split() for l in open("closure.dat") if not l.startswith("#")]
fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.6))
a.plot([int(r[0])/60 for r in rss], [int(r[1])/1024 for r in rss], "o-", ms=2)
a.set_xlabel("wall time (min)"); a.set_ylabel("resident memory (MiB)"); a.set_ylim(0, 100)
a.set_title("hardSphereFoam RSS, sampled every 30 s")
b.semilogy([float(r[0]) for r in clo], [abs(float(r[1]))/max(float(r[2]), 1e-30) for r in clo], ",")
b.set_xlabel("simulated time (s)"); b.set_ylabel("|closure error| / dissipated energy")
b.set_title("energy budget closure (eq. 2.64)")
fig.tight_layout()
fig.savefig("soak.png", dpi=110)

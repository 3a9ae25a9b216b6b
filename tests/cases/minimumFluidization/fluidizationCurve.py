#!/usr/bin/python3
# Reads the u_mf sweep (postProcessing/bedPressureDrop.dat, summary.json) and checks the
# classic fluidization curve: below u_mf the pressure drop follows Ergun for the bed's
# measured cell layers, above it stays at the buoyant weight per area, and the u_mf read
# off the curve (Ergun-form fit of the fixed-bed branch meeting the plateau) lies within
# 5% of the code's Ergun value (uMfLayeredErgun). Prints the figures; non-zero exit on failure.
import json
import sys

import numpy as np

summary = json.load(open("postProcessing/summary.json"))
with open("postProcessing/bedPressureDrop.dat") as f:
    names = f.readline().lstrip("#").split()
data = np.loadtxt("postProcessing/bedPressureDrop.dat", comments="#")
col = {n: data[:, k] for k, n in enumerate(names)}

weight = summary["buoyantWeightPerArea"]
u_mf = summary["uMfLayeredErgun"]
settled = col["time"] > 0.15 + 1e-9                    # statisticsStartTime: the bed measured
u, dp, ergun = col["superficialVelocity"], col["pressureDrop"], col["ergunFixedBed"]

fixed = settled & (u < 0.8*u_mf)
plateau = settled & (u > 1.3*u_mf)
ergun_ratio = np.mean(dp[fixed]/ergun[fixed])
plateau_ratio = np.mean(dp[plateau])/weight
# fixed-bed branch in Ergun's form dp = a u + b u^2, read off where it meets the plateau
a, b = np.linalg.lstsq(np.column_stack([u[fixed], u[fixed]**2]), dp[fixed], rcond=None)[0]
level = np.mean(dp[plateau])
u_read = (-a + np.sqrt(a*a + 4*b*level))/(2*b) if b > 0 else level/a

print(f"uMfLayeredErgun: {u_mf:.5f}")
print(f"uMfReadOff: {u_read:.5f}")
print(f"uMfReadOffToErgun: {u_read/u_mf:.4f}")
print(f"fixedBedPressureDropToErgun: {ergun_ratio:.4f}")
print(f"plateauPressureDropToWeight: {plateau_ratio:.4f}")
print(f"bedVoidFraction: {summary['bedVoidFraction']:.4f}")

ok = abs(u_read/u_mf - 1) < 0.05 and abs(ergun_ratio - 1) < 0.1 and abs(plateau_ratio - 1) < 0.05
if not ok:
    print("FAIL: u_mf read-off within 5%, fixed bed within 10% of Ergun, plateau within 5% of the weight")
sys.exit(0 if ok else 1)

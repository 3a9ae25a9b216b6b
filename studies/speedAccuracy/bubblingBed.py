"""The bubbling-bed scene of the speed-accuracy study (issue 13): Table 3.1's base case continued from the
tutorial's developed state at 2 s (tutorials/bubblingBed/developed/2) with each model choice, and its
measures over windows, each with its standard error from the window-to-window scatter.

Measures (window W s, default 0.5: longer than the pressure signal's correlation time, about 0.3 s in
this bed, docs/validation.md):
  dpToWeight        time-averaged bed pressure drop over the buoyant weight per area (bedPressureDrop.dat)
  dpStd             standard deviation of the pressure drop within a window (eq. 2.56), Pa
  dpFrequency       the dominant frequency of the pressure drop: the peak of the window's power spectrum
                    (Hann, zero-padded to 0.05 Hz), Hz
  bedHeight         the bed's mass centre (eq. 3.8, flowStructure.dat), m
  granularTemp      the granular temperature (eq. 2.54, flowStructure.dat), (m/s)^2
  EkinToEtot        E_kin/E_tot (Table A1's column, energyBudget.dat)
  voidProfile       the time-averaged layer-mean void fraction over height (alpha at write times): the
                    error is the root-mean-square difference from the reference's profile (absolute)
  bubbleDiameter    the mean 2-D equivalent bubble diameter (bin/plotting's detector), m
  bubbleRise        the mean rise velocity of the bubbles tracked between write times, m/s
Errors are relative (value/reference - 1), except voidProfile's; the uncertainty combines both
standard errors. A measure's standard error is the larger of the windows' scatter and, for the
time series (pressure drop, its fluctuation, bed height, granular temperature, E_kin/E_tot), the
series' own: sigma sqrt(2 tau/n) with Sokal's integrated autocorrelation time. Both miss variation
slower than the 2.5-s record (the bed alternates between livelier and calmer spells over seconds:
docs/validation.md), so the exact model at the tutorial's DT continued to 10 s (run.py's
bubblingBed-hardSphere_long) sets a floor: the scatter of each measure between its three 2.5-s
windows (2.5-5, 5-7.5, 7.5-10 s), times sqrt(2) for a difference of two windows.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'common'))
from bubbleWake import case_bubble_statistics  # noqa: E402
from studyStats import load_tableA1, read_cell_field, standard_error, time_dirs, windows  # noqa: E402

NX, NY, WIDTH, HEIGHT = 20, 40, 0.1, 0.4        # tutorials/bubblingBed/system/blockMeshDict
START = 2.0                                     # the developed state
MEASURES = ('dpToWeight', 'dpStd', 'dpFrequency', 'bedHeight', 'granularTemp', 'EkinToEtot', 'voidProfile',
            'bubbleDiameter', 'bubbleRise')
ABSOLUTE = ('voidProfile',)


def dominant_frequency(t, p):
    """The frequency (Hz) of the largest peak of the power spectrum of p(t) (mean removed, Hann window)."""
    dt = float(np.median(np.diff(t)))
    x = (p - p.mean())*np.hanning(len(p))
    n = max(len(p), int(round(1/(0.05*dt))))        # zero-padded to a 0.05-Hz grid
    power = np.abs(np.fft.rfft(x, n))**2
    f = np.fft.rfftfreq(n, dt)
    power[f < 0.5] = 0                              # below two cycles per window: drift, not bubbling
    return float(f[int(np.argmax(power))])


def layer_profile(case, t0, t1):
    """Mean over the write times in (t0, t1] of the layer-mean void fraction (NY values, bottom up)."""
    rows = [read_cell_field(os.path.join(d, 'alpha')).reshape(NY, NX).mean(axis=1)
            for t, d in time_dirs(case) if t0 < t <= t1 + 1e-9 and os.path.isfile(os.path.join(d, 'alpha'))]
    return np.mean(rows, axis=0) if rows else None


def bubbles(case, t0, t1):
    """Mean bubble diameter and rise velocity over the write times in (t0, t1] (studies/common's
    bubble statistics: bin/plotting's detector)."""
    s = case_bubble_statistics(case, t0, NX, NY, WIDTH, HEIGHT, t1=t1)
    return s['bubbleDiameter'], s['bubbleRiseVelocity']


def series_standard_error(x):
    """Standard error of the mean of a correlated series: sigma sqrt(2 tau/n), tau the integrated
    autocorrelation time in samples (Sokal's window: the smallest M >= 5 tau(M))."""
    y = np.asarray(x, dtype=float) - np.mean(x)
    n = len(y)
    if n < 4 or y.var() == 0:
        return math.nan
    f = np.fft.rfft(y, 2*n)
    ac = np.fft.irfft(f*np.conj(f))[:n]/(np.arange(n, 0, -1)*y.var())
    tau = 0.5
    for m in range(1, n//2):
        tau = 0.5 + ac[1:m + 1].sum()
        if m >= 5*tau:
            break
    return float(y.std()*math.sqrt(2*max(tau, 0.5)/n))


def measures(case, t0, t1, width, weight):
    """{measure: (mean over the windows, standard error)} of a case over [t0, t1]; voidProfile as
    (profile, per-layer standard errors)."""
    tA = load_tableA1()
    pp = os.path.join(case, 'postProcessing')
    dp = tA.series(os.path.join(pp, 'bedPressureDrop.dat'))
    fs = tA.series(os.path.join(pp, 'flowStructure.dat'))
    eb = tA.series(os.path.join(pp, 'energyBudget.dat'))
    per = {m: [] for m in MEASURES}
    for a, b in windows(t0, t1, width):
        sel = (dp['time'] > a) & (dp['time'] <= b + 1e-9)
        p = dp['pressureDrop'][sel]
        per['dpToWeight'].append(p.mean()/weight)
        per['dpStd'].append(p.std())
        per['dpFrequency'].append(dominant_frequency(dp['time'][sel], p))
        fsel = (fs['time'] > a) & (fs['time'] <= b + 1e-9)
        per['bedHeight'].append(fs['massCentre'][fsel].mean())
        per['granularTemp'].append(fs['theta'][fsel].mean())
        esel = (eb['time'] > a) & (eb['time'] <= b + 1e-9)
        per['EkinToEtot'].append(np.mean(eb['Ekin'][esel]/(eb['Ekin'][esel] + eb['Erot'][esel] + eb['Epot'][esel])))
        per['voidProfile'].append(layer_profile(case, a, b))
        d, u = bubbles(case, a, b)
        per['bubbleDiameter'].append(d)
        per['bubbleRise'].append(u)
    out = {m: (float(np.nanmean(v)), standard_error(v)) for m, v in per.items() if m != 'voidProfile'}
    # the series' own correlation (Sokal) where it is larger than the windows' scatter
    sel = (dp['time'] > t0) & (dp['time'] <= t1 + 1e-9)
    p = dp['pressureDrop'][sel]
    fsel = (fs['time'] > t0) & (fs['time'] <= t1 + 1e-9)
    esel = (eb['time'] > t0) & (eb['time'] <= t1 + 1e-9)
    ek = eb['Ekin'][esel]/(eb['Ekin'][esel] + eb['Erot'][esel] + eb['Epot'][esel])
    sokal = {'dpToWeight': series_standard_error(p/weight),
             'dpStd': 0.5*series_standard_error((p - p.mean())**2)/max(p.std(), 1e-300),   # se(s) = se(s^2)/(2 s)
             'bedHeight': series_standard_error(fs['massCentre'][fsel]),
             'granularTemp': series_standard_error(fs['theta'][fsel]), 'EkinToEtot': series_standard_error(ek)}
    for m, u in sokal.items():
        if math.isfinite(u):
            out[m] = (out[m][0], max(out[m][1], u))
    profiles = np.array([p for p in per['voidProfile'] if p is not None])
    out['voidProfile'] = (profiles.mean(axis=0), profiles.std(axis=0, ddof=1)/math.sqrt(len(profiles))
                          if len(profiles) > 1 else np.full(NY, math.nan))
    return out


def window_floor(windows):
    """{measure: floor}: the scatter of one measure between windows of the same length of one long
    run (a list of measures() dicts), the standard deviation relative to the mean (voidProfile: the
    RMS over the layers of the standard deviation)."""
    out = {}
    for m in MEASURES:
        v = np.array([w[m][0] for w in windows])
        if m == 'voidProfile':
            out[m] = float(np.sqrt(np.mean(v.std(axis=0, ddof=1)**2)))
        else:
            out[m] = float(np.nanstd(v, ddof=1)/abs(np.nanmean(v)))
    return out


def window_mean(windows):
    """Measures of several windows as one: the mean, +- the windows' scatter over sqrt(their number)."""
    out = {}
    for m in MEASURES:
        v = np.array([np.asarray(w[m][0]) for w in windows])
        out[m] = (v.mean(axis=0), v.std(axis=0, ddof=1)/math.sqrt(len(v)))
        if m != 'voidProfile':
            out[m] = (float(out[m][0]), float(out[m][1]))
    return out


def errors(ours, ref, floor=None, ref_windows=1):
    """{measure: (error, uncertainty)} of a point's measures against the reference's (the mean of
    ref_windows windows); the uncertainty at least the window floor times sqrt(1 + 1/ref_windows)
    (a window and the reference's mean of the same physics differ by that much)."""
    out = {}
    for m in MEASURES:
        (v, u), (r, ur) = ours[m], ref[m]
        if m == 'voidProfile':
            d = v - r
            err, unc = float(np.sqrt(np.mean(d*d))), float(np.sqrt(np.mean(u*u + ur*ur)))
        else:
            err, unc = v/r - 1, math.hypot(u/r, v*ur/(r*r))
        out[m] = (err, max(unc, math.sqrt(1 + 1/ref_windows)*(floor or {}).get(m, 0.0)))
    return out


def scalar(m):
    """A measure's value for the JSON table (profiles as lists)."""
    v, u = m
    return [np.asarray(v).tolist(), np.asarray(u).tolist()]

# Power spectral density of the bed pressure drop (Welch's method, numpy only) and its figure.
import numpy as np

from .common import InputError, fmt_t, save

MIN_SEGMENT = 8            # samples per Welch segment at the least


def uniform_series(t, y):
    """(dt, y) on a uniform time grid: the samples themselves when their spacing is uniform
    (to 1e-6), else y interpolated linearly onto the median spacing (and noted)."""
    dt = np.diff(t)
    if dt.size == 0 or not np.all(dt > 0):
        raise InputError("bedPressureDrop.dat: times not strictly increasing")
    step = float(np.median(dt))
    if np.max(np.abs(dt - step)) <= 1e-6 * step:
        return step, y, False
    tu = np.arange(t[0], t[-1] + 0.5 * step, step)
    return step, np.interp(tu, t, y), True


def segment_length(n):
    """The largest power of two <= n/4: seven or more half-overlapping segments."""
    if n < 4 * MIN_SEGMENT:
        raise InputError(f"bedPressureDrop.dat: {n} samples, a spectrum needs at least "
                         f"{4 * MIN_SEGMENT}")
    return 1 << int(np.floor(np.log2(n / 4)))


def welch(y, fs, nperseg):
    """One-sided power spectral density by Welch's method: periodic Hann window, segments
    overlapping by half, each less its mean; as scipy.signal.welch's defaults.
    Returns (frequencies [Hz], density [unit^2/Hz], number of segments)."""
    step = nperseg - nperseg // 2
    nseg = (len(y) - nperseg) // step + 1
    win = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(nperseg) / nperseg)
    idx = np.arange(nperseg)[None, :] + step * np.arange(nseg)[:, None]
    seg = y[idx]
    seg = seg - seg.mean(axis=1, keepdims=True)
    spec = np.abs(np.fft.rfft(seg * win, axis=1)) ** 2 / (fs * np.sum(win ** 2))
    spec[:, 1:] *= 2.0
    if nperseg % 2 == 0:
        spec[:, -1] /= 2.0           # the Nyquist bin has no negative twin
    return np.fft.rfftfreq(nperseg, 1.0 / fs), spec.mean(axis=0), nseg


def pressure_spectrum(p, t_from):
    """The bed pressure drop's PSD from t_from on: a dict with the frequencies, density,
    the dominant frequency (largest density but at 0 Hz), resolution and sampling."""
    t, y = p["time"], p["pressureDrop"]
    keep = np.isfinite(y) & (t >= (t_from if t_from is not None else -np.inf))
    t, y = t[keep], y[keep]
    dt, yu, resampled = uniform_series(t, y)
    nperseg = segment_length(len(yu))
    f, psd, nseg = welch(yu, 1.0 / dt, nperseg)
    k = 1 + int(np.argmax(psd[1:]))
    return {"frequency": f, "density": psd, "dominantFrequency": float(f[k]),
            "frequencyResolution": float(f[1]), "segmentLength": nperseg, "segments": nseg,
            "samples": len(yu), "sampleInterval": dt, "resampled": resampled,
            "from": float(t[0]), "to": float(t[-1])}


def spectrum_summary(sp):
    """The numbers of the spectrum for plotBed.json."""
    return {k: sp[k] for k in ("dominantFrequency", "frequencyResolution", "segmentLength",
                               "segments", "samples", "sampleInterval", "resampled",
                               "from", "to")}


def fig_spectrum(plt, case_name, sp, out):
    f, psd, fd = sp["frequency"], sp["density"], sp["dominantFrequency"]
    fig, ax = plt.subplots(figsize=(9, 5), layout="constrained")
    ax.semilogy(f[1:], psd[1:], color="tab:blue", lw=1.3, label="Welch PSD")
    k = int(np.argmin(np.abs(f - fd)))
    ax.plot([fd], [psd[k]], "o", color="tab:red", ms=8,
            label=f"dominant frequency {fd:.3g} Hz")
    ax.axvline(fd, color="tab:red", lw=0.8, ls="--")
    ax.set_xlim(0, min(f[-1], max(25.0, 5 * fd)))
    ax.set_xlabel("frequency f [Hz]")
    ax.set_ylabel(r"PSD of $\Delta p$ [Pa$^2$/Hz]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper right", fontsize=10)
    ax.set_title(f"{case_name}: pressure-drop spectrum, t = {fmt_t(sp['from'])}-"
                 f"{fmt_t(sp['to'])} s ({sp['segments']} segments of {sp['segmentLength']}, "
                 f"resolution {sp['frequencyResolution']:.3g} Hz)", fontsize=11)
    save(fig, out)

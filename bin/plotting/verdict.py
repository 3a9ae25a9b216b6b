# The verdict a researcher reads first: the bed's regime and its headline numbers, from summary.json and plotBed's analyses.
import numpy as np

# A bubble as wide as 2/3 of the column is a slug: slugging sets in when the bubbles grow to
# the order of the bed width (Kunii and Levenspiel, Fluidization Engineering, ch. 5; Stewart
# and Davidson's criterion d_b > D/2 to 2/3 D).
SLUG_WIDTH_FRACTION = 2.0 / 3.0
# Slugging when at least this share of the write times holds a slug (one slug passing is
# not a regime).
SLUG_TIME_SHARE = 0.25


def _window(series, t_from):
    return [p for p in series if t_from is None or p["time"] >= t_from - 1e-12]


# The dominant frequency counts when it lies at least this many spectrum bins above zero.
MIN_FREQUENCY_BINS = 4


def resolved(sp):
    """Whether the spectrum resolves its dominant frequency (MIN_FREQUENCY_BINS bins)."""
    return bool(sp) and sp["dominantFrequency"] >= MIN_FREQUENCY_BINS * sp["frequencyResolution"]


def regime(s, bubbles, t_from=None):
    """(name, reason): 'fixed bed' below u_mf, 'no bubbles' above it without any bubble,
    'slugging' when slugs (bubbles of 2/3 of the width) are there in a quarter of the write
    times or more, 'bubbling' otherwise."""
    per_time = _window(bubbles["perTime"], t_from)
    width = s["domainMaxX"] - s["domainMinX"]
    u_ratio = s["superficialVelocity"] / s["uMf"] if s.get("uMf") and "superficialVelocity" in s else None
    u_text = f"u = {u_ratio:.3g} u_mf" if u_ratio is not None else "u/u_mf not in the summary"
    if u_ratio is not None and u_ratio < 1:
        return "fixed bed", u_text
    if not per_time or not any(p["count"] for p in per_time):
        return "no bubbles", f"{u_text}, no bubble at {len(per_time)} write times"
    largest = [max(b["diameter"] for b in p["bubbles"]) for p in per_time if p["bubbles"]]
    slugs = sum(d >= SLUG_WIDTH_FRACTION * width for d in largest) / len(per_time)
    name = "slugging" if slugs >= SLUG_TIME_SHARE else "bubbling"
    return name, (f"{u_text}; a bubble {SLUG_WIDTH_FRACTION:.2g} of the "
                  f"{100 * width:.3g} cm width or wider at {100 * slugs:.0f}% of the write times")


def verdict(s, results, t_from=None):
    """The verdict's lines, and its numbers as a dict (for plotBed.json)."""
    b, h, sp = results["bubbles"], results["bedHeight"], results["pressureSpectrum"]
    name, reason = regime(s, b, t_from)
    per_time = _window(b["perTime"], t_from)
    diameters = [x["diameter"] for p in per_time for x in p["bubbles"]]
    keep = [i for i, t in enumerate(h["time"]) if t_from is None or t >= t_from - 1e-12]
    numbers = {"regime": name, "reason": reason, "writeTimes": len(per_time),
               "meanBubbleCount": float(np.mean([p["count"] for p in per_time])) if per_time else 0.0,
               "meanBubbleDiameter": float(np.mean(diameters)) if diameters else None,
               "bedSurface": float(np.mean([h["surface"][i] for i in keep])) if keep else None,
               "pressureDropToWeightRatio": s.get("pressureDropToWeightRatio"),
               "pressureDropStdToMean": (s["pressureDropStd"] / s["pressureDropMean"]
                                         if s.get("pressureDropMean") else None),
               "bedMassCentre": s.get("bedMassCentre"),
               "dominantFrequency": sp["dominantFrequency"] if resolved(sp) else None,
               "frequencyResolution": sp["frequencyResolution"] if sp else None,
               "wallSecondsPerSimulatedSecond": s.get("wallSecondsPerSimulatedSecond")}
    return _lines(numbers, s, t_from), numbers


def _lines(n, s, t_from):
    window = f"from {t_from:g} s" if t_from is not None else "all write times"
    lines = [f"Verdict: {n['regime']} ({n['reason']})"]
    if n["meanBubbleDiameter"] is not None:
        lines.append(f"  bubbles: {n['meanBubbleCount']:.2g} on average at {n['writeTimes']} write "
                     f"times {window}, mean diameter {100 * n['meanBubbleDiameter']:.2g} cm")
    if n["pressureDropToWeightRatio"] is not None:
        lines.append(f"  pressure drop / buoyant weight {n['pressureDropToWeightRatio']:.3g} "
                     f"(standard deviation {100 * n['pressureDropStdToMean']:.2g}% of the mean; "
                     f"statistics from {s.get('statisticsStartTime', 0):g} s)")
    if n["bedSurface"] is not None:
        lines.append(f"  bed surface {100 * n['bedSurface']:.3g} cm (mean over the write times), "
                     f"solids mass centre {100 * n['bedMassCentre']:.3g} cm")
    if n["dominantFrequency"] is not None:
        lines.append(f"  dominant pressure-drop frequency {n['dominantFrequency']:.3g} Hz")
    elif n["frequencyResolution"] is not None:
        lines.append(f"  dominant pressure-drop frequency not resolved: the spectrum's bins are "
                     f"{n['frequencyResolution']:.3g} Hz wide over this window (a bubbling bed's "
                     "1-5 Hz needs several seconds)")
    if n["wallSecondsPerSimulatedSecond"] is not None:
        lines.append(f"  cost {n['wallSecondsPerSimulatedSecond']:.4g} wall s per simulated s")
    return lines

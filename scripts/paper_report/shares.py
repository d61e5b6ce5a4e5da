"""Table 1's shares in the lifetimes reports, and the energy threshold where one meets a target."""

import math


def constant_fraction(entry, kind):
    """The share of `kind` ("direct", "indirect") energy on links valid over the whole
    animation, in a lifetimes report or one of its sensitivity entries; None where that kind
    carries no energy."""
    return entry["table1"][kind + "_constant_fraction"]


def threshold_meeting(entries, kind, target):
    """The energy threshold at which strad's constant fraction reaches `target`, interpolated
    linearly in log(threshold) between the two thresholds that bracket it; None if none do."""
    points = [(e["energy_threshold"], constant_fraction(e, kind))
              for e in entries if constant_fraction(e, kind) is not None]
    points.sort()
    for (t0, f0), (t1, f1) in zip(points, points[1:]):
        if t0 > 0 and (f0 - target) * (f1 - target) <= 0 and f0 != f1:
            w = (target - f0) / (f1 - f0)
            return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
    return None

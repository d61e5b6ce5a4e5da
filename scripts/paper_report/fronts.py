"""The sweeps' Pareto fronts: a mode's over all its oracles, and each space-time oracle's."""


def pooled_front(sweep, mode):
    """The run indices of the mode's front over all its oracles."""
    fronts = [f for f in sweep["fronts"] if f["mode"] == mode]
    return max(fronts, key=lambda f: len(f["oracles"]))["runs"] if fronts else []


def fronts_by_oracle(sweep):
    """Each space-time oracle's own front: oracle -> its run indices."""
    return {f["oracles"][0]: set(f["runs"]) for f in sweep["fronts"]
            if f["mode"] == "spacetime" and len(f["oracles"]) == 1}

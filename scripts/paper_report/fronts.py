"""The sweeps' Pareto fronts: a mode's over all its oracles, and each space-time oracle's."""


def pooled_front(sweep, mode):
    """The run indices of the mode's front over all its oracles."""
    fronts = [f for f in sweep["fronts"] if f["mode"] == mode]
    return max(fronts, key=lambda f: len(f["oracles"]))["runs"] if fronts else []


def levels_with_work(sweep):
    """Each equal_error_speedup entry with the equal_work_speedup entry at the same level (the
    sweep writes both lists level by level), or None in a sweep written before the work."""
    work = sweep.get("equal_work_speedup", [])
    return [(entry, work[i] if i < len(work) else None)
            for i, entry in enumerate(sweep["equal_error_speedup"])]


def fronts_by_oracle(sweep):
    """Each space-time oracle's own front: oracle -> its run indices."""
    return {f["oracles"][0]: set(f["runs"]) for f in sweep["fronts"]
            if f["mode"] == "spacetime" and len(f["oracles"]) == 1}

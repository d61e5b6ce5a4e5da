"""Where the workflow's reports are under REPORTS, and reading them (None where one is missing)."""

import json
import os

SCENES = ("actor", "light")
# The scenes the oracles are compared on: the paper's two, the Cornell box with a flying cube,
# and a shadow lasting one frame (scripts/make_scenes.py).
ORACLE_SCENES = SCENES + ("cornell-moving", "blocker-blink")
DOUBLING_RUNS = 3  # space-time solves of each scene; the fastest is kept (the machine is shared)


def load(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def bench_path(reports, scene):
    return os.path.join(reports, scene + "-bench.json")


def lifetimes_path(reports, scene):
    return os.path.join(reports, scene + "-lifetimes.json")


def sweep_path(reports, scene):
    return os.path.join(reports, "sweeps", scene + "-sweep.json")


def doubling_path(reports, scene, run):
    return os.path.join(reports, "doubling", "%s-spacetime-%d.json" % (scene, run))




def frame_path(reports, scene, frame):
    return os.path.join(reports, "frames", "%s-frame-%d.png" % (scene, frame))


def movie_path(reports, scene):
    return os.path.join(reports, "movies", "%s-side-by-side.png" % scene)


def found(path_of, reports, scenes):
    """(scene, report) of every scene whose report path_of(reports, scene) exists."""
    return [(s, r) for s in scenes for r in [load(path_of(reports, s))] if r]


def fastest_doubling_run(reports, scene):
    runs = [r for r in (load(doubling_path(reports, scene, k))
                        for k in range(1, DOUBLING_RUNS + 1)) if r]
    return min(runs, key=lambda r: r["timing"]["total_s"]) if runs else None


def load_reference(sweep):
    """The reference file a sweep was judged against, where it can be found (its path is
    relative to the directory the workflow ran in)."""
    return load(sweep["reference"]["file"])

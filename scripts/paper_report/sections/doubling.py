"""Section 4: the space-time solve of ACTOR against ACTOR-150, its animation doubled, and
longer animations solved whole and in windows."""

import os
import re

from ..paper import PAPER_DOUBLING
from ..reports import DOUBLING_RUNS, doubling_path, fastest_doubling_run, load
from ..text import count, jump, megabytes, percent, seconds, table

NOTE = (
    "\nACTOR-150 (`scenes/actor-150.json`) has the same paths over twice the time, at the "
    "same frame rate. Both are solved in space-time only, each by `strad solve --mode "
    "spacetime` in a process of its own so that the peak memory is the solve's alone, %d "
    "times, the fastest kept: on this shared machine one solve's time varies by tens of "
    "percent, whereas the rays and form factors (the work) do not vary. The "
    "frame-by-frame cost of 150 frames is twice that of 75 by construction, and solving it "
    "would take longer than the rest of the job. Peak memory is mostly what every solve "
    "holds whatever its hierarchy (libraries, the scene's Embree BVH, thread arenas: "
    "compare the frame-by-frame peak in section 1), so the hierarchy bytes measure the "
    "hierarchy's growth.\n")

COUNTS = ("elements", "links", "time_splits", "rays", "form_factors")


def growth(a, b):
    return "%+.0f %%" % (100 * (b / a - 1))


def row(name, value, show, base, doubled, paper=""):
    """A quantity (value of a report) of both solves, shown, its growth and the paper's."""
    a, b = value(base), value(doubled)
    return [name, show(a), show(b), growth(a, b), paper]


def section_doubling(reports):
    out = ["\n## 4. Doubling the animation (ACTOR, 75 -> 150 frames)\n\n"]
    base, doubled = (fastest_doubling_run(reports, s) for s in ("actor", "actor-150"))
    if base is None or doubled is None:
        return out + ["Not run (needs %s and %s).\n" % (
            doubling_path(reports, "actor", 1), doubling_path(reports, "actor-150", 1))]
    rows = [
        row("time", lambda r: r["timing"]["total_s"], seconds, base, doubled,
            "+%d %%" % PAPER_DOUBLING["time"]),
        row("peak memory", lambda r: r["memory"]["peak_rss_bytes"], megabytes, base, doubled,
            "+%d %%" % PAPER_DOUBLING["memory"]),
        row("hierarchy bytes", lambda r: r["memory"]["hierarchy_bytes"], megabytes, base,
            doubled),
    ]
    rows += [row(key, lambda r, key=key: r["counts"][key], count, base, doubled)
             for key in COUNTS]
    out.append(table(["space-time", "ACTOR (75 frames)", "ACTOR-150 (150 frames)", "strad",
                      "paper"], rows))
    out.append(NOTE % DOUBLING_RUNS)
    return out


LENGTHS_NOTE = (
    "\nACTOR played forth and back (`scripts/make_scenes.py --long-actor FRAMES`: the actors "
    "walk their paths backward on every second pass of 75 frames), solved in space-time at "
    "the eps above, each in a process of its own: whole, one hierarchy over every frame, and "
    "in windows of at most %s frames, each a hierarchy of its own, with visibility structures "
    "over its own frames, freed before the next (`--window-frames`, docs/formulation.md "
    "section 10). The peak RSS is read when the solve ends; the report is then streamed to its "
    "file, not held as text. Ratios are to the whole solve of 75 "
    "frames. Frame by frame's time is its bench time for 75 frames (section 3) times the "
    "length over 75, by construction. Single timings on a shared machine; the modelled work "
    "(section 1), which the machine's load does not move, gives the same ratio without its "
    "noise.\n")


def length_runs(reports, how):
    """{frames: report} of the long-animation solves made `how` (whole, windows)."""
    folder = os.path.join(reports, "lengths")
    runs = {}
    if not os.path.isdir(folder):
        return runs
    for name in os.listdir(folder):
        match = re.fullmatch(r"actor-(\d+)-%s\.json" % how, name)
        if match:
            runs[int(match.group(1))] = load(os.path.join(folder, name))
    return runs


def section_lengths(reports, benches):
    out = ["\n### Long animations: whole and in windows (ACTOR played forth and back)\n\n"]
    whole, windows = length_runs(reports, "whole"), length_runs(reports, "windows")
    base = whole.get(75)
    if base is None:
        return out + ["Not run (needs %s).\n" % os.path.join(reports, "lengths",
                                                             "actor-75-whole.json")]
    bench = dict(benches).get("actor")
    per_frame = bench["static"]["timing"]["total_s"] / 75 if bench else None

    def cells(run):
        if run is None:
            return ["", "", "", ""]
        t, m = run["timing"]["total_s"], run["memory"]["peak_rss_bytes"]
        work = (ratio(run["work"]["modelled_s"], base["work"]["modelled_s"])
                if "work" in run and "work" in base else "n/a")
        return ["%s (%s)" % (seconds(t), ratio(t, base["timing"]["total_s"])), work,
                "%s (%s)" % (megabytes(m), ratio(m, base["memory"]["peak_rss_bytes"])),
                megabytes(run["memory"]["hierarchy_bytes"])]

    rows = []
    for frames in sorted(set(whole) | set(windows)):
        fbf = seconds(per_frame * frames) if per_frame else ""
        rows.append([str(frames)] + cells(whole.get(frames)) + cells(windows.get(frames)) + [fbf])
    some = next(iter(windows.values()), None)
    length = some["settings"]["window_frames"] if some else "?"
    out.append(table(["frames", "whole: time", "modelled work", "peak RSS", "hierarchy bytes",
                      "windows: time", "modelled work", "peak RSS", "hierarchy bytes",
                      "frame by frame: time"], rows))
    out.append(LENGTHS_NOTE % length)
    return out


def ratio(a, b):
    return "%.2fx" % (a / b)


SEAMS_NOTE = (
    "\nEach scene solved in space-time at its defaults in windows (`--window-frames`), judged "
    "against the reference, beside the sweep's run of the same oracle and time basis over the "
    "whole animation (section 1's sweeps). Flicker and the temporal jump are those of SPEC "
    "section 5 (docs/spec-extensions.md): at a seam the jump is the whole change from one frame "
    "to the next, as between two frames of frame by frame. Times are one thread's, as the "
    "sweeps'.\n")


def windows_runs(reports):
    """(scene, window frames, variant, report) of the windowed solves against the reference."""
    folder = os.path.join(reports, "windows")
    runs = []
    for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        match = re.fullmatch(r"(.+)-spacetime-window(\d+)-(.+)\.json", name)
        if match:
            runs.append((match.group(1), int(match.group(2)), match.group(3),
                         load(os.path.join(folder, name))))
    return runs


def whole_run(reports, scene, windowed):
    """The sweep's space-time run at a windowed run's settings, over the whole animation."""
    folder = os.path.join(reports, "sweeps", scene)
    same = ("eps", "min_area", "oracle", "time_basis")
    for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        run = load(os.path.join(folder, name))
        if run["mode"] == "spacetime" and all(
                run["settings"].get(k) == windowed["settings"].get(k) for k in same):
            return run
    return None


def section_seams(reports):
    out = ["\n### The seams of windows, against the reference\n\n"]
    rows = []
    for scene, frames, name, windowed in windows_runs(reports):
        whole = whole_run(reports, scene, windowed)
        if whole is None:
            continue
        for label, run in (("whole", whole), ("windows of %d" % frames, windowed)):
            accuracy = run["accuracy"]
            rows.append([scene.upper(), name, label, percent(accuracy["error"]["mean_rel_rms"]),
                         percent(accuracy["flicker"]), jump(accuracy),
                         count(run["counts"]["links"]),
                         megabytes(run["memory"]["hierarchy_bytes"]),
                         seconds(run["timing"]["total_s"])])
    if not rows:
        return out + ["Not run (needs %s).\n" % os.path.join(reports, "windows")]
    out.append(table(["scene", "variant", "solved", "error (mean)", "flicker",
                      "temporal jump (mean)", "links", "hierarchy bytes", "time"], rows))
    out.append(SEAMS_NOTE)
    return out

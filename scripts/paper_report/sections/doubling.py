"""Section 4: the space-time solve of ACTOR against ACTOR-150, its animation doubled."""

from ..paper import PAPER_DOUBLING
from ..reports import DOUBLING_RUNS, doubling_path, fastest_doubling_run
from ..text import count, megabytes, seconds, table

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

"""--summary: the sweeps', benches' and lifetimes' headline numbers beside the paper's, as text."""

from .fronts import levels_with_work
from .shares import constant_fraction
from .paper import PAPER
from .reports import load
from .text import oracle_of

ACTOR, LIGHT = PAPER["actor"], PAPER["light"]


def summary(paths):
    """The sweeps' equal-error speedups, the bench reports' same-settings speedups and the
    lifetimes reports' Table 1 beside the paper's, as text (a report's kind is its format or
    "mode"); missing files are skipped (a dry run writes none)."""
    reports = [r for r in (load(path) for path in paths) if r]
    sweeps = [r for r in reports if r["format"] == "strad-sweep/1"]
    benches = [r for r in reports if r.get("mode") == "bench"]
    lifetimes = [r for r in reports if r.get("mode") == "lifetimes"]
    return "\n".join(sweep_lines(sweeps) + [""] + bench_lines(benches) + [""] +
                     lifetimes_lines(lifetimes))


def speedup_text(entry):
    if "speedup" in entry:
        return "%.2fx (%.1f s / %.1f s)%s" % (entry["speedup"], entry["static_s"],
                                              entry["spacetime_s"], oracle_of(entry))
    return "not reached by " + " and ".join(entry["unreached"])


def sweep_lines(sweeps):
    lines = ["Equal-error speedups against converged references (paper, at its own accuracy: "
             "ACTOR %gx, LIGHT %gx):" % (ACTOR["speedup"], LIGHT["speedup"])]
    for r in sweeps:
        for entry, work in levels_with_work(r):
            lines.append("%-8s at %5.1f %% error%s: %s" % (
                r["scene"], 100 * entry["error"],
                " (frame by frame's default)" if entry["level"] == "static default" else "",
                speedup_text(entry)))
            if work:
                lines.append("%-8s   in modelled work: %s" % ("", speedup_text(work)))
        lines.append("%-8s reference self-error %.1f %%" % (
            r["scene"], 100 * r["reference"]["self_error"]))
    return lines


def bench_lines(benches):
    lines = ["Both modes, same settings (paper: ACTOR %gx faster at %gx memory, LIGHT %gx at "
             "%gx):" % (ACTOR["speedup"], ACTOR["memory_ratio"], LIGHT["speedup"],
                        LIGHT["memory_ratio"]),
             "%-8s %10s %10s %8s %8s %10s %10s %7s %7s" % (
                 "scene", "static s", "s-t s", "speedup", "memory", "hierarchy", "max err",
                 "tsplits", "pushdn")]
    for r in benches:
        c, st = r["comparison"], r["spacetime"]
        lines.append("%-8s %10.1f %10.1f %7.2fx %7.2fx %9.2fx %9.2f%% %7d %7d" % (
            r["scene"], r["static"]["timing"]["total_s"], st["timing"]["total_s"], c["speedup"],
            c["memory_ratio"], c["hierarchy_ratio"], 100 * c["error"]["max_rel_rms"],
            st["counts"]["time_splits"], st["counts"]["pushdowns"]))
    return lines


def lifetimes_lines(lifetimes):
    lines = ["Table 1, energy constant over the whole animation (paper: ACTOR %.1f %% / "
             "%.1f %%," % (ACTOR["direct_constant"], ACTOR["indirect_constant"]),
             "LIGHT %.1f %% / %.1f %%):" % (LIGHT["direct_constant"], LIGHT["indirect_constant"])]
    for r in lifetimes:
        lines.append("%-8s direct %5.1f %%  indirect %5.1f %%  coherence bound %.2f" % (
            r["scene"], 100 * (constant_fraction(r, "direct") or 0),
            100 * (constant_fraction(r, "indirect") or 0), r["coherence_bound"]))
    return lines

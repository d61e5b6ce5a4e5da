"""Section 1: the speed/accuracy trade of both modes against converged references."""

from ..figures.sweeps import pareto
from ..fronts import levels_with_work, pooled_front
from ..paper import PAPER
from ..reports import load_reference
from .frames import movie_links
from ..text import (count, describe_settings, jump, mode_name, oracle_of, percent, seconds,
                    speedup_cell, table)

INTRODUCTION = (
    "Each mode is run at several settings (`strad sweep`, one `strad solve --reference` "
    "a job in the workflow); each run's error is its distance from a converged reference "
    "(`strad reference`): per reference frame, the relative RMS difference "
    "of the radiosity as the solver holds it, area-weighted over the faces that do not "
    "emit, on the reference's evaluation grid; the max over the reference frames is the "
    "error here. The front of each mode is the runs no other run of that mode beats in "
    "both time and error. The equal-error speedup is the time each mode's front needs to "
    "reach an error, interpolated log-log between the runs that bracket it, and their "
    "ratio; space-time's is its fastest oracle's there, each oracle on its own front "
    "(section 2). The paper's speedups are at its own (unmeasured) accuracy.\n\n")

NOT_REACHED = (
    "\"not reached\": no two runs of that mode's front bracket that error, so the "
    "time it needs is not measured: the sweep's grid (workflow/config.yaml) does "
    "not bracket it. Where every run of a front is below the error, the front needs "
    "at most its fastest run's time, which bounds the speedup (\"at least\", \"at "
    "most\").\n\n")

REFERENCE_NOTE = (
    "A path-traced reference (`--method path-tracing`) estimates the radiosity at each grid "
    "point by Monte Carlo paths, with no hierarchy: its self-error is its standard error, "
    "which adds in quadrature to the error of what it judges (at a quarter of an error, 3 % "
    "of it). Its cross-check is the frame-by-frame reference solved at fine settings "
    "(`--method hierarchical-radiosity`, which judged the sweeps before), judged against it "
    "as a solution is: leaves, and smooth reconstruction. A solved reference's self-error is "
    "its difference from the same frames solved at twice its eps and min area; a third solve "
    "at four times gives the observed order p of the convergence and, if the errors of the "
    "three are independent (they add in quadrature), its own error. "
    "Flicker: the RMS over consecutive reference frames of the change in the solution minus "
    "the change in the reference, relative to the reference (0 for a steady bias); the smooth "
    "error is that of the smooth reconstruction, what `render --smooth` shows.\n\n")

JOBS_NOTE = ("In the workflow each solve is a job of its own, a process with one thread "
             "(`sweeps.threads` in workflow/config.yaml), two at a time on 2 cores; %s.\n")


def timing_note(sweeps):
    """How the runs were timed: once each, or the median of the runs of `strad solve --repeat`."""
    repeats = {len(r["timing"].get("repeat_total_s", [0])) for _, s in sweeps for r in s["runs"]}
    if repeats == {1}:
        return "each solve timed once (a profile's `repeats`)"
    return ("each solve's time the median of %s runs (a profile's `repeats`, `strad solve "
            "--repeat`)" % " or ".join(str(n) for n in sorted(repeats)))


def section_trade(sweeps, figures, reports):
    out = ["## 1. The speed/accuracy trade, against converged references\n\n"]
    if not sweeps:
        return out + ["No sweep report found (reports/sweeps/SCENE-sweep.json).\n"]
    out.append(INTRODUCTION)
    if figures.available():
        out.append("![Pareto fronts](%s)\n\n" % pareto(figures, sweeps))
    out.append("### Equal-error speedups\n\n")
    out.append(speedups_table(sweeps))
    out.append(NOT_REACHED)
    out.append(MODELLED_WORK % model_fit(sweeps))
    out.append("### Each mode at its defaults, and the reference\n\n")
    out.append(defaults_table(sweeps))
    out.append(references_table(sweeps))
    out.append(REFERENCE_NOTE)
    out.append(movie_links(reports, [scene for scene, _ in sweeps]))
    out.append("### Every run\n\n")
    out.append(runs_table(sweeps))
    out.append(JOBS_NOTE % timing_note(sweeps))
    return out


MODELLED_WORK = (
    "The speedup in modelled work reads the same fronts with each run's modelled work in "
    "place of its time: its counts of shadow rays, form factors and links gathered over, "
    "weighted by each mode's unit costs, which `strad_micro` measured once (BM_UnitCosts, "
    "solver/analysis/work_model.h, docs/accuracy.md). The same input and settings give the "
    "same work on any machine at any load, so these ratios do not move from run to run; "
    "measured over modelled time, per mode over this run's solves: %s.\n\n")


def speedup_row(scene, entry, work):
    label = ("%s (frame by frame's default)" % percent(entry["error"])
             if entry["level"] == "static default" else percent(entry["error"]))
    return [scene.upper(), label,
            seconds(entry["static_s"]) if "static_s" in entry else "not reached",
            seconds(entry["spacetime_s"]) + oracle_of(entry)
            if "spacetime_s" in entry else "not reached",
            speedup_cell(entry), speedup_cell(work) + oracle_of(work) if work else "n/a",
            "%.2fx" % PAPER[scene]["speedup"]]


def speedups_table(sweeps):
    rows = [speedup_row(scene, entry, work)
            for scene, sweep in sweeps for entry, work in levels_with_work(sweep)]
    return table(["scene", "error", "frame by frame", "space-time", "speedup",
                  "speedup in modelled work", "paper's speedup"], rows)


def model_fit(sweeps):
    """Per mode, the median and range of measured over modelled time over the sweeps' runs
    that did work enough to time (a tenth of a second)."""
    parts = []
    for mode in ("static", "spacetime"):
        ratios = sorted(r["timing"]["total_s"] / r["work"]["modelled_s"]
                        for _, sweep in sweeps for r in sweep["runs"]
                        if r["mode"] == mode and r.get("work", {}).get("modelled_s", 0) > 0.1)
        if ratios:
            parts.append("%s %.2f (%.2f to %.2f, %d solves)" % (
                mode_name(mode), ratios[len(ratios) // 2], ratios[0], ratios[-1], len(ratios)))
    return "; ".join(parts) if parts else "no run reports its work"


def defaults_table(sweeps):
    rows = []
    for scene, sweep in sweeps:
        for mode in ("static", "spacetime"):
            i = sweep["default_runs"].get(mode)
            if i is None:
                continue
            r = sweep["runs"][i]
            rows.append([scene.upper(), mode_name(mode), seconds(r["timing"]["total_s"]),
                         percent(r["error"]["mean_rel_rms"]), percent(r["error"]["p95_rel_rms"]),
                         percent(r["error"]["max_rel_rms"]),
                         percent(r["smooth_error"]["max_rel_rms"]), percent(r["flicker"]),
                         jump(r)])
    return table(["scene", "mode (default settings)", "time", "error, mean",
                  "error, p95", "error, max", "smooth error, max", "flicker", "temporal jump"],
                 rows)


def reference_cells(reference):
    """A solved reference's own error estimated and observed order, the solved reference's
    difference from a path-traced one (its cross-check), and the reference's time, from the
    reference file (n/a where it is not found or does not say)."""
    estimated, order, cross_check, timing = "n/a", "n/a", "n/a", "n/a"
    if reference:
        convergence = reference["self_error"].get("convergence")
        if convergence:
            estimated = percent(convergence["estimated_max_rel_rms"])
            order = "%.2f" % convergence["order"]
        check = reference.get("cross_check")
        if check:
            cross_check = "%s (smooth %s)" % (percent(check["difference"]["max_rel_rms"]),
                                              percent(check["smooth_difference"]["max_rel_rms"]))
        t = reference["timing"]
        timing = seconds(t["total_s"] + t.get("coarser_s", 0) + t.get("coarsest_s", 0))
    return estimated, order, cross_check, timing


def describe_reference(info):
    """How a sweep's reference was made."""
    tracing = info.get("path_tracing")
    if tracing:
        return "path tracing, %s paths a point" % count(tracing["paths_per_point"])
    return describe_settings(info["settings"])


def reference_row(scene, sweep):
    info = sweep["reference"]
    estimated, order, cross_check, timing = reference_cells(load_reference(sweep))
    static_default = sweep["default_runs"].get("static")
    ratio = ("%.1fx" % (sweep["runs"][static_default]["error"]["max_rel_rms"] /
                        info["self_error"])
             if static_default is not None and info["self_error"] > 0 else "n/a")
    frames = info["frames"]
    return [scene.upper(), describe_reference(info),
            "%d (stride %d)" % (len(frames), frames[1] - frames[0]) if len(frames) > 1 else "1",
            percent(info["self_error"]), estimated, order, ratio, cross_check, timing]


def references_table(sweeps):
    return table(["scene", "reference", "frames", "self-error (max)",
                  "its own error, estimated", "observed order", "f-b-f default / self-error",
                  "solved reference's difference from it", "reference's time"],
                 [reference_row(scene, sweep) for scene, sweep in sweeps])

def runs_table(sweeps):
    rows = []
    for scene, sweep in sweeps:
        fronts = {m: set(pooled_front(sweep, m)) for m in ("static", "spacetime")}
        for i, r in enumerate(sweep["runs"]):
            rows.append([scene.upper(), r["mode"], describe_settings(r["settings"]),
                         seconds(r["timing"]["total_s"]),
                         seconds(r["work"]["modelled_s"]) if "work" in r else "n/a",
                         percent(r["error"]["max_rel_rms"]),
                         percent(r["smooth_error"]["max_rel_rms"]), percent(r["flicker"]),
                         jump(r), count(r["counts"]["elements"]),
                         "yes" if i in fronts[r["mode"]] else ""])
    return table(["scene", "mode", "settings", "time", "modelled work", "error, max",
                  "smooth error, max",
                  "flicker", "temporal jump", "elements", "on the front"], rows)

#!/usr/bin/python3
"""Writes reports/paper.md: strad's reproduction of Damez & Sillion 1999 beside the paper's figures.

Reads the JSON reports that the workflow (workflow/Snakefile, run by scripts/reproduce.sh) writes
under REPORTS (the sweeps of ACTOR and LIGHT against their references, bench and lifetimes of
both, the space-time solve of ACTOR-150, the direct-only solves) and the side-by-side frames it
renders, draws the plots under REPORTS/figures with matplotlib, and writes REPORTS/paper.md. It
leads with the speed/accuracy trade. A missing report leaves its section saying so instead of
failing.

  paper_report.py [--reports DIR] [--wall-time SECONDS]
  paper_report.py --pick-frames BENCH_REPORT   # prints the two frames worth rendering: "k1,k2"
  paper_report.py --summary REPORT...   # prints sweep, bench and lifetimes reports beside the paper
"""

import argparse
import json
import math
import os
import sys
import time

SCENES = ("actor", "light")
# The scenes the oracles are compared on: the paper's two, the Cornell box with a flying cube,
# and a shadow lasting one frame (scripts/make_scenes.py).
ORACLE_SCENES = SCENES + ("cornell-moving", "blocker-blink")
MB = 1024.0 * 1024.0

# The paper's figures (Damez & Sillion 1999, section 4): per scene, the frame-by-frame time
# (per frame, times the frame count), the space-time time, both memories in MB.
PAPER = {
    "actor": {"frames": 75, "static_per_frame_s": 11.5, "static_s": 862, "spacetime_s": 335,
              "speedup": 2.57, "static_mb": 11, "spacetime_mb": 112, "memory_ratio": 10,
              "indirect_speedup": 4, "direct_constant": 69.1, "indirect_constant": 49.5},
    "light": {"frames": 75, "static_per_frame_s": 18.1, "static_s": 1357, "spacetime_s": 671,
              "speedup": 2.02, "static_mb": 14.3, "spacetime_mb": 237, "memory_ratio": 17,
              "indirect_speedup": 3, "direct_constant": 63.9, "indirect_constant": 42.7},
}
PAPER_DOUBLING = {"time": 55, "memory": 60}  # percent increase, space-time, 75 -> 150 frames


def load(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def bench_path(reports, scene):
    return os.path.join(reports, scene + "-bench.json")


def lifetimes_path(reports, scene):
    return os.path.join(reports, scene + "-lifetimes.json")


DOUBLING_RUNS = 3  # space-time solves of each scene; the fastest is kept (the machine is shared)


def doubling_path(reports, scene, run):
    return os.path.join(reports, "doubling", "%s-spacetime-%d.json" % (scene, run))


def fastest_doubling_run(reports, scene):
    runs = [r for r in (load(doubling_path(reports, scene, k))
                        for k in range(1, DOUBLING_RUNS + 1)) if r]
    return min(runs, key=lambda r: r["timing"]["total_s"]) if runs else None


def sweep_path(reports, scene):
    return os.path.join(reports, "sweeps", scene + "-sweep.json")


def direct_path(reports, scene, mode):
    return os.path.join(reports, "direct", "%s-%s-direct.json" % (scene, mode))


def frame_path(reports, scene, frame):
    return os.path.join(reports, "frames", "%s-frame-%d.png" % (scene, frame))


def pick_frames(bench):
    """The frame where the two modes differ most, and one from the middle of the animation
    (or a quarter from an end) far enough from it to show something else."""
    errors = bench["comparison"]["error"]["per_frame"]
    n = len(errors)
    worst = max(range(n), key=lambda k: errors[k])
    other = next(k for k in (n // 2, n // 4, 3 * n // 4, 0) if abs(k - worst) >= n // 8)
    return sorted({worst, other})


def seconds(x):
    return "%.1f s" % x if x >= 10 else "%.2f s" % x


def megabytes(x):
    return "%.1f MB" % (x / MB)


def percent(x):
    return "n/a" if x is None else "%.1f %%" % (100 * x)


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n\n"


class Figures:
    """The PNG plots, drawn only when matplotlib is importable."""

    def __init__(self, reports):
        self.directory = os.path.join(reports, "figures")
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            import matplotlib.ticker as ticker
            self.plt = plt
            self.ticker = ticker
        except ImportError:
            self.plt = None

    def available(self):
        return self.plt is not None

    def save(self, figure, name):
        os.makedirs(self.directory, exist_ok=True)
        path = os.path.join(self.directory, name)
        figure.tight_layout()
        figure.savefig(path, dpi=100)
        self.plt.close(figure)
        return os.path.join("figures", name)

    def histograms(self, lifetimes):
        """Fig. 2: energy against the number of frames a link stays valid, runs over the whole
        animation left out as in the paper (they are Table 1's share)."""
        plt = self.plt
        figure, axes = plt.subplots(len(lifetimes), 2, figsize=(10, 3.2 * len(lifetimes)),
                                    squeeze=False)
        for row, (scene, report) in enumerate(lifetimes):
            frames = report["frames"]
            for column, kind in enumerate(("direct", "indirect")):
                pairs = [(n, e) for n, e in report["histogram"][kind] if n < frames]
                # The histogram holds average power per frame; the totals, power summed over
                # the frames.
                total = report["totals"][kind]["energy"] / frames
                ax = axes[row][column]
                ax.bar([n for n, _ in pairs], [100 * e / total for _, e in pairs], width=1.0,
                       color="tab:orange" if kind == "direct" else "tab:blue")
                ax.set_xlim(0, frames)
                ax.set_xlabel("frames a link stays valid")
                ax.set_ylabel("%% of the %s energy" % kind)
                ax.set_title("%s, %s links (valid over all %d frames: %s, not shown)" % (
                    scene.upper(), kind, frames,
                    percent(report["table1"][kind + "_constant_fraction"])), fontsize=9)
        return self.save(figure, "fig2-lifetime-histograms.png")

    def scene_panels(self, reports, height):
        """A figure with one panel per (scene, report), side by side."""
        figure, axes = self.plt.subplots(1, len(reports), figsize=(5.2 * len(reports), height),
                                         squeeze=False)
        return figure, zip(axes[0], reports)

    @staticmethod
    def finish_panel(ax, scene, xlabel, ylabel):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(scene.upper())
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)

    def pareto(self, sweeps):
        """Time against max error of every run, each mode's front joined, log-log."""
        figure, panels = self.scene_panels(sweeps, 4)
        for ax, (scene, sweep) in panels:
            runs = sweep["runs"]
            for mode, color, label in (("static", "tab:gray", "frame by frame"),
                                       ("spacetime", "tab:green", "space-time")):
                mine = [r for r in runs if r["mode"] == mode]
                ax.scatter([100 * r["error"]["max_rel_rms"] for r in mine],
                           [r["timing"]["total_s"] for r in mine], color=color, s=18, alpha=0.6)
                front = pooled_front(sweep, mode)
                ax.plot([100 * runs[i]["error"]["max_rel_rms"] for i in front],
                        [runs[i]["timing"]["total_s"] for i in front], "-o", color=color,
                        label=label + " (front)")
            for mode, marker in (("static", "s"), ("spacetime", "D")):
                i = sweep["default_runs"].get(mode)
                if i is not None:
                    ax.scatter([100 * runs[i]["error"]["max_rel_rms"]],
                               [runs[i]["timing"]["total_s"]], marker=marker, s=80,
                               facecolors="none", edgecolors="black",
                               label="%s default" % ("frame by frame" if mode == "static"
                                                     else "space-time"))
            ax.axvline(100 * sweep["reference"]["self_error"], color="tab:red", ls=":",
                       label="reference self-error")
            ax.set_xscale("log")
            ax.set_yscale("log")
            # Errors span less than a decade: every tick labelled; times only at the decades.
            plain = self.ticker.FuncFormatter(lambda value, _: "%g" % value)
            ax.xaxis.set_major_formatter(plain)
            ax.xaxis.set_minor_formatter(plain)
            ax.yaxis.set_major_formatter(plain)
            self.finish_panel(ax, scene, "max error over reference frames (%, non-emitting faces)",
                              "time for the whole animation (s)")
        return self.save(figure, "pareto.png")

    def oracle_fronts(self, sweeps):
        """Each space-time oracle's front beside frame by frame's, log-log."""
        figure, panels = self.scene_panels(sweeps, 4)
        for ax, (scene, sweep) in panels:
            runs = sweep["runs"]
            for front in sweep["fronts"]:
                if front["mode"] == "static":
                    label, style = "frame by frame", {"color": "black", "ls": "--"}
                elif len(front["oracles"]) == 1:
                    label, style = "space-time, " + front["oracles"][0], {}
                else:
                    continue
                ax.plot([100 * runs[i]["error"]["max_rel_rms"] for i in front["runs"]],
                        [runs[i]["timing"]["total_s"] for i in front["runs"]], "-o",
                        label=label, markersize=4, **style)
            ax.set_xscale("log")
            ax.set_yscale("log")
            plain = self.ticker.FuncFormatter(lambda value, _: "%g" % value)
            ax.xaxis.set_major_formatter(plain)
            ax.yaxis.set_major_formatter(plain)
            self.finish_panel(ax, scene, "max error over reference frames (%)", "time (s)")
        return self.save(figure, "oracle-fronts.png")

    def table1_sensitivity(self, lifetimes):
        """Table 1's constant fractions against the energy threshold, the paper's as lines."""
        figure, panels = self.scene_panels(lifetimes, 3.6)
        for ax, (scene, report) in panels:
            entries = report.get("sensitivity", [])
            thresholds = [100 * e["energy_threshold"] for e in entries]
            for kind, color in (("direct", "tab:orange"), ("indirect", "tab:blue")):
                fractions = [100 * (e["table1"][kind + "_constant_fraction"] or 0)
                             for e in entries]
                ax.plot(thresholds, fractions, "-o", color=color, label="strad, " + kind)
                paper = PAPER[scene][kind + "_constant"]
                ax.axhline(paper, color=color, ls="--", label="paper, %s (%.1f %%)" % (
                    kind, paper))
                meets = threshold_meeting(entries, kind, paper / 100)
                if meets is not None:
                    ax.axvline(100 * meets, color=color, ls=":")
            ax.set_xscale("log")
            self.finish_panel(ax, scene, "energy threshold (%)",
                              "energy on links valid all animation (%)")
        return self.save(figure, "table1-sensitivity.png")

    def errors(self, benches):
        plt = self.plt
        figure, ax = plt.subplots(figsize=(8, 3.5))
        for scene, report in benches:
            per_frame = report["comparison"]["error"]["per_frame"]
            line, = ax.plot(range(len(per_frame)), [100 * e for e in per_frame],
                            label=scene.upper() + ", all surfaces")
            reflector = report["comparison"].get("reflector_error")
            if reflector:
                ax.plot(range(len(per_frame)), [100 * e for e in reflector["per_frame"]], "--",
                        color=line.get_color(), label=scene.upper() + ", non-emitting faces")
        ax.set_xlabel("frame")
        ax.set_ylabel("relative RMS difference (%)")
        ax.set_title("space-time against frame-by-frame radiosity, per frame")
        ax.set_ylim(0, ax.get_ylim()[1] * 1.3)  # room for the legend above the curves
        ax.legend(fontsize=8, ncol=2, loc="upper center")
        ax.grid(alpha=0.3)
        return self.save(figure, "error-per-frame.png")

    def cost(self, benches):
        plt = self.plt
        figure, axes = plt.subplots(1, 2, figsize=(10, 3.8))
        names = [scene.upper() for scene, _ in benches]
        positions = range(len(benches))
        metrics = (("time (s)", lambda r: r["timing"]["total_s"]),
                   ("peak memory (MB)", lambda r: r["memory"]["peak_rss_bytes"] / MB))
        for ax, (label, value) in zip(axes, metrics):
            for offset, mode, color in ((-0.2, "static", "tab:gray"),
                                        (0.2, "spacetime", "tab:green")):
                values = [value(report[mode]) for _, report in benches]
                bars = ax.bar([p + offset for p in positions], values, width=0.4, color=color,
                              label="frame by frame" if mode == "static" else "space-time")
                ax.bar_label(bars, fmt="%.1f", fontsize=8)
            ax.set_xticks(list(positions))
            ax.set_xticklabels(names)
            ax.set_ylabel(label)
            ax.legend()
        axes[0].set_title("whole animation (75 frames)")
        axes[1].set_title("peak resident set size")
        return self.save(figure, "time-memory.png")


def pooled_front(sweep, mode):
    """The run indices of the mode's front over all its oracles."""
    fronts = [f for f in sweep["fronts"] if f["mode"] == mode]
    return max(fronts, key=lambda f: len(f["oracles"]))["runs"] if fronts else []


def threshold_meeting(entries, kind, target):
    """The energy threshold at which strad's constant fraction reaches `target`, interpolated
    linearly in log(threshold) between the two thresholds that bracket it; None if none do."""
    points = [(e["energy_threshold"], e["table1"][kind + "_constant_fraction"])
              for e in entries if e["table1"][kind + "_constant_fraction"] is not None]
    points.sort()
    for (t0, f0), (t1, f1) in zip(points, points[1:]):
        if t0 > 0 and (f0 - target) * (f1 - target) <= 0 and f0 != f1:
            w = (target - f0) / (f1 - f0)
            return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
    return None


def never_meets(entries, kind, target):
    """Where strad's share stays when no threshold brings it to the paper's."""
    fractions = [e["table1"][kind + "_constant_fraction"] for e in entries]
    known = [f for f in fractions if f is not None]
    if not known:
        return "n/a"
    side = "above" if min(known) > target else "below"
    closest = min(known, key=lambda f: abs(f - target))
    return "%s at every threshold (closest %s)" % (side, percent(closest))


def describe_settings(settings):
    return "eps %g, min area %g, %s" % (settings["eps"], settings["min_area"], settings["oracle"])


def load_reference(sweep):
    """The reference file a sweep was judged against, where it can be found."""
    return load(sweep["reference"]["file"])


def speedup_cell(entry):
    """An equal-error speedup, or the sweep's bound on it where a front lies wholly below the
    level (speedup_at_least, speedup_at_most)."""
    if "speedup" in entry:
        return "**%.2fx**" % entry["speedup"]
    for key, words in (("speedup_at_least", "at least"), ("speedup_at_most", "at most")):
        if key in entry:
            return "%s %s" % (words, ratio_text(entry[key]))
    return "n/a"


def ratio_text(x):
    """A ratio to two significant figures under 1 (0.048x), one decimal above."""
    return "%.2gx" % x if x < 1 else "%.1fx" % x


def oracle_of(entry):
    """The fastest space-time oracle at a level, when the sweep compared several."""
    return " (`%s`)" % entry["spacetime_oracle"] if "spacetime_oracle" in entry else ""


def section_trade(sweeps, figures):
    out = ["## 1. The speed/accuracy trade, against converged references\n\n"]
    if not sweeps:
        return out + ["No sweep report found (reports/sweeps/SCENE-sweep.json).\n"]
    out.append(
        "Each mode is run at several settings (`strad sweep`, one `strad solve --reference` "
        "a job in the workflow); each run's error is its distance from a converged frame-by-"
        "frame reference (`strad reference`): per reference frame, the relative RMS difference "
        "of the radiosity as the solver holds it, area-weighted over the faces that do not "
        "emit, on the reference's evaluation grid; the max over the reference frames is the "
        "error here. The front of each mode is the runs no other run of that mode beats in "
        "both time and error. The equal-error speedup is the time each mode's front needs to "
        "reach an error, interpolated log-log between the runs that bracket it, and their "
        "ratio; space-time's is its fastest oracle's there, each oracle on its own front "
        "(section 2). The paper's speedups are at its own (unmeasured) accuracy.\n\n")
    if figures.available():
        out.append("![Pareto fronts](%s)\n\n" % figures.pareto(sweeps))
    rows = []
    for scene, sweep in sweeps:
        for entry in sweep["equal_error_speedup"]:
            label = ("%s (frame by frame's default)" % percent(entry["error"])
                     if entry["level"] == "static default" else percent(entry["error"]))
            rows.append([scene.upper(), label,
                         seconds(entry["static_s"]) if "static_s" in entry else "not reached",
                         seconds(entry["spacetime_s"]) + oracle_of(entry)
                         if "spacetime_s" in entry else "not reached",
                         speedup_cell(entry),
                         "%.2fx" % PAPER[scene]["speedup"]])
    out.append("### Equal-error speedups\n\n")
    out.append(table(["scene", "error", "frame by frame", "space-time", "speedup",
                      "paper's speedup"], rows))
    out.append("\"not reached\": no two runs of that mode's front bracket that error, so the "
               "time it needs is not measured: the sweep's grid (workflow/config.yaml) does "
               "not bracket it. Where every run of a front is below the error, the front needs "
               "at most its fastest run's time, which bounds the speedup (\"at least\", \"at "
               "most\").\n\n")

    out.append("### Each mode at its defaults, and the reference\n\n")
    rows = []
    for scene, sweep in sweeps:
        runs = sweep["runs"]
        for mode in ("static", "spacetime"):
            i = sweep["default_runs"].get(mode)
            if i is None:
                continue
            r = runs[i]
            rows.append([scene.upper(), "frame by frame" if mode == "static" else "space-time",
                         seconds(r["timing"]["total_s"]), percent(r["error"]["mean_rel_rms"]),
                         percent(r["error"]["p95_rel_rms"]), percent(r["error"]["max_rel_rms"]),
                         percent(r["smooth_error"]["max_rel_rms"]), percent(r["flicker"])])
    out.append(table(["scene", "mode (default settings)", "time", "error, mean",
                      "error, p95", "error, max", "smooth error, max", "flicker"], rows))
    rows = []
    for scene, sweep in sweeps:
        info = sweep["reference"]
        reference = load_reference(sweep)
        estimated, order, timing = "n/a", "n/a", "n/a"
        if reference:
            convergence = reference["self_error"].get("convergence")
            if convergence:
                estimated = percent(convergence["estimated_max_rel_rms"])
                order = "%.2f" % convergence["order"]
            t = reference["timing"]
            timing = seconds(t["total_s"] + t["coarser_s"] + t["coarsest_s"])
        static_default = sweep["default_runs"].get("static")
        ratio = ("%.1fx" % (sweep["runs"][static_default]["error"]["max_rel_rms"] /
                            info["self_error"])
                 if static_default is not None and info["self_error"] > 0 else "n/a")
        rows.append([scene.upper(), describe_settings(info["settings"]),
                     "%d (stride %d)" % (len(info["frames"]), info["frames"][1] - info["frames"][0])
                     if len(info["frames"]) > 1 else "1",
                     percent(info["self_error"]), estimated, order, ratio, timing])
    out.append(table(["scene", "reference settings", "frames", "self-error (max)",
                      "its own error, estimated", "observed order", "f-b-f default / self-error",
                      "reference's time"], rows))
    out.append(
        "The self-error is the reference's difference from the same frames solved at twice its "
        "eps and min area (conservative: it holds that coarser solve's own error). A third "
        "solve at four times gives the observed order p of the convergence, and, if the errors "
        "of the three are independent (they add in quadrature), the reference's own error. "
        "Flicker: the RMS over consecutive reference frames of the change in the solution minus "
        "the change in the reference, relative to the reference (0 for a steady bias); the smooth "
        "error is that of the smooth reconstruction, what `render --smooth` shows.\n\n")

    out.append("### Every run\n\n")
    rows = []
    for scene, sweep in sweeps:
        fronts = {m: set(pooled_front(sweep, m)) for m in ("static", "spacetime")}
        for i, r in enumerate(sweep["runs"]):
            rows.append([scene.upper(), r["mode"], describe_settings(r["settings"]),
                         seconds(r["timing"]["total_s"]), percent(r["error"]["max_rel_rms"]),
                         percent(r["smooth_error"]["max_rel_rms"]), percent(r["flicker"]),
                         "{:,}".format(r["counts"]["elements"]),
                         "yes" if i in fronts[r["mode"]] else ""])
    out.append(table(["scene", "mode", "settings", "time", "error, max", "smooth error, max",
                      "flicker", "elements", "on the front"], rows))
    out.append("In the workflow each solve is a job of its own, a process with one thread "
               "(`sweeps.threads` in workflow/config.yaml), two at a time on 2 cores.\n")
    return out


def oracle_runs_at(sweep, settings):
    """The space-time runs at `settings`' eps and min area, one per oracle."""
    return [(i, r) for i, r in enumerate(sweep["runs"])
            if r["mode"] == "spacetime" and r["settings"]["eps"] == settings["eps"]
            and r["settings"]["min_area"] == settings["min_area"]]


def section_oracles(sweeps, figures):
    out = ["\n## 2. Refinement oracles compared (issue 8)\n\n"]
    sweeps = [(s, r) for s, r in sweeps if r.get("equal_error_speedup_by_oracle")]
    if not sweeps:
        return out + ["No sweep with several space-time oracles found.\n"]
    out.append(
        "Every oracle of `strad --help` (docs/oracles.md) swept in space-time against the same "
        "frame-by-frame runs and the same converged reference, as in section 1. The speedup "
        "of an oracle is read off its own front (`equal_error_speedup_by_oracle`).\n\n")
    if figures.available():
        out.append("![Each oracle's front](%s)\n\n" % figures.oracle_fronts(sweeps))
    rows = []
    for scene, sweep in sweeps:
        for oracle, entries in sorted(sweep["equal_error_speedup_by_oracle"].items()):
            cells = []
            for entry in entries:
                cells.append("%s at %s" % (speedup_cell(entry).strip("*"),
                                           percent(entry["error"])))
            rows.append([scene, oracle] + ["; ".join(cells)])
    out.append("### Equal-error speedup over frame by frame, per oracle\n\n")
    out.append(table(["scene", "oracle", "speedup at error (first: frame by frame's default "
                      "run, where swept)"], rows))
    out.append("### Each oracle at the same settings\n\n")
    rows = []
    for scene, sweep in sweeps:
        runs = sweep["runs"]
        default = sweep["default_runs"].get("spacetime")
        settings = runs[default]["settings"] if default is not None else next(
            r["settings"] for r in runs if r["mode"] == "spacetime")
        fronts = {f["oracles"][0]: set(f["runs"]) for f in sweep["fronts"]
                  if f["mode"] == "spacetime" and len(f["oracles"]) == 1}
        for i, r in oracle_runs_at(sweep, settings):
            c = r["counts"]
            rows.append([scene, r["settings"]["oracle"], "eps %g, min area %g" % (
                r["settings"]["eps"], r["settings"]["min_area"]),
                seconds(r["timing"]["total_s"]), percent(r["error"]["max_rel_rms"]),
                percent(r["flicker"]), "{:,}".format(c["links"]), "{:,}".format(c["time_splits"]),
                "{:,}".format(c["pushdowns"]), megabytes(r["memory"]["hierarchy_bytes"]),
                "yes" if i in fronts.get(r["settings"]["oracle"], ()) else ""])
    out.append(table(["scene", "oracle", "settings", "time", "error, max", "flicker", "links",
                      "time splits", "pushdowns", "elements + links", "on its front"], rows))
    out.append(
        "BLOCKER-BLINK's shadow lasts frame 10 only, a reference frame: an oracle that misses "
        "it, or spreads it into its neighbours, shows there as a large max error. Pushdowns are "
        "the links moved down to children of an element already split the other way (issue "
        "8.3, not done: docs/oracles.md).\n")
    return out


def same_settings(benches):
    """Whether every bench ran both modes at one eps, as the paper did, rather than each at its
    own default (comparison.same_settings)."""
    return all(r["comparison"]["same_settings"] for _, r in benches)


def settings_note(benches):
    """What the bench speedups compare."""
    if same_settings(benches):
        eps = sorted({r["static"]["settings"]["eps"] for _, r in benches})
        return ("**These are same-settings speedups**: both modes at eps %s and the default min "
                "area, whose errors differ (section 1 compares them at equal error). " %
                " and ".join("%g" % e for e in eps))
    return ("**These speedups are at each mode's default eps** (frame by frame %s, space-time "
            "%s), not at equal error (section 1). " % tuple(
                ", ".join(sorted({"%g" % r[m]["settings"]["eps"] for _, r in benches}))
                for m in ("static", "spacetime")))


def section_results(benches):
    if not benches:
        return ["\n## 3. Both modes (the paper's section 4 results)\n\nNo bench report found.\n"]
    out = ["\n## 3. Both modes, %s (the paper's section 4 results)\n\n" % (
        "same settings" if same_settings(benches) else "each at its defaults")]
    rows = []
    for scene, r in benches:
        p, s, t, c = PAPER[scene], r["static"], r["spacetime"], r["comparison"]
        frames = r["frames"]
        rows.append([scene.upper(), "paper", "%d s (%.1f s x %d)" % (
            p["static_s"], p["static_per_frame_s"], p["frames"]), "%d s" % p["spacetime_s"],
            "%.2fx" % p["speedup"], "%g MB" % p["static_mb"], "%g MB" % p["spacetime_mb"],
            "%gx" % p["memory_ratio"], "\"almost identical\""])
        rows.append([scene.upper(), "strad", "%s (%s x %d)" % (
            seconds(s["timing"]["total_s"]), seconds(s["timing"]["total_s"] / frames), frames),
            seconds(t["timing"]["total_s"]), "%.2fx" % c["speedup"],
            megabytes(s["memory"]["peak_rss_bytes"]), megabytes(t["memory"]["peak_rss_bytes"]),
            "%.2fx" % c["memory_ratio"], "%s mean, %s max" % (
                percent(c["error"]["mean_rel_rms"]), percent(c["error"]["max_rel_rms"]))])
    out.append(table(["scene", "", "frame by frame", "space-time", "speedup", "memory, f-b-f",
                      "memory, s-t", "memory ratio", "difference per frame"], rows))
    out.append(settings_note(benches) +
        "Time is the whole solve of the 75 frames, in one process for both modes (`strad bench`, "
        "frame by frame first); memory is the peak resident set size (VmHWM) when each mode "
        "ends: the frame-by-frame solution holds one frame at a time, as the paper's does. "
        "The difference per frame is the relative RMS difference, area-weighted over all "
        "surfaces on a common evaluation grid, between the space-time and the frame-by-frame "
        "radiosity at that frame (`comparison.error`). The paper ran on a 195 MHz R10000; "
        "strad on %s (%d cores).\n" % (
            benches[0][1]["run"]["machine"]["cpu_model"],
            benches[0][1]["run"]["machine"]["cores"]))
    rows = []
    for scene, r in benches:
        c = r["comparison"]
        reflector = c.get("reflector_error")
        rows.append([scene.upper(), "%.2fx" % c["hierarchy_ratio"],
                     "%s / %s" % (megabytes(r["static"]["memory"]["hierarchy_bytes"]),
                                  megabytes(r["spacetime"]["memory"]["hierarchy_bytes"])),
                     "%s mean, %s max" % (percent(reflector["mean_rel_rms"]),
                                          percent(reflector["max_rel_rms"]))
                     if reflector else "n/a",
                     "%s mean, %s max" % (percent(c["object_error"]["mean_rel_rms"]),
                                          percent(c["object_error"]["max_rel_rms"]))])
    out.append("\nThe solver's own bytes (elements and links held, peak; `memory.hierarchy_bytes`), "
               "the difference per frame over the non-emitting faces only "
               "(`comparison.reflector_error`: the emitters' radiosity dominates the norm of the "
               "all-surface one) and the difference of each object's mean radiosity "
               "(`comparison.object_error`):\n\n")
    out.append(table(["scene", "hierarchy ratio", "f-b-f / s-t hierarchy",
                      "difference, non-emitting faces", "object mean radiosity difference"],
                     rows))

    out.append("\n### Counts (frame by frame: summed over the 75 frames)\n\n")
    keys = ("elements", "links", "space_splits", "time_splits", "pushdowns", "iterations",
            "rays", "form_factors")
    rows = []
    for scene, r in benches:
        for mode in ("static", "spacetime"):
            counts = r[mode]["counts"]
            rows.append([scene.upper(), mode] + ["{:,}".format(counts[k]) for k in keys])
    out.append(table(["scene", "mode"] + list(keys), rows))

    out.append("\n### Where the time goes (s)\n\n")
    rows = []
    for scene, r in benches:
        for mode in ("static", "spacetime"):
            t = r[mode]["timing"]
            rows.append([scene.upper(), mode, "%.2f" % t["total_s"], "%.2f" % t["refine_s"],
                         "%.2f" % t["visibility_s"], "%.2f" % t["form_factor_s"],
                         "%.2f" % t["refine_overhead_s"] if "refine_overhead_s" in t else "n/a",
                         "%.2f" % t["gather_s"],
                         "%.2f" % t["push_pull_s"]])
    out.append(table(["scene", "mode", "total", "refine", "of which visibility",
                      "of which form factors", "refine overhead", "gather", "push-pull"], rows))
    out.append("\nRefinement includes the visibility and form factors of the links it creates "
               "(their times summed over the worker threads, so they can exceed refine's wall "
               "time); total = refine + gather + push-pull. The refine overhead is refinement "
               "outside visibility and form factors, per worker thread: refine - (visibility + "
               "form factors) / threads (bookkeeping, splits, and threads idle beside serial "
               "parts).\n")
    return out


def section_doubling(reports):
    out = ["\n## 4. Doubling the animation (ACTOR, 75 -> 150 frames)\n\n"]
    base, doubled = (fastest_doubling_run(reports, s) for s in ("actor", "actor-150"))
    if base is None or doubled is None:
        return out + ["Not run (needs %s and %s).\n" % (
            doubling_path(reports, "actor", 1), doubling_path(reports, "actor-150", 1))]

    def growth(a, b):
        return "%+.0f %%" % (100 * (b / a - 1))

    rows = [
        ["time", seconds(base["timing"]["total_s"]), seconds(doubled["timing"]["total_s"]),
         growth(base["timing"]["total_s"], doubled["timing"]["total_s"]),
         "+%d %%" % PAPER_DOUBLING["time"]],
        ["peak memory", megabytes(base["memory"]["peak_rss_bytes"]),
         megabytes(doubled["memory"]["peak_rss_bytes"]),
         growth(base["memory"]["peak_rss_bytes"], doubled["memory"]["peak_rss_bytes"]),
         "+%d %%" % PAPER_DOUBLING["memory"]],
        ["hierarchy bytes", megabytes(base["memory"]["hierarchy_bytes"]),
         megabytes(doubled["memory"]["hierarchy_bytes"]),
         growth(base["memory"]["hierarchy_bytes"], doubled["memory"]["hierarchy_bytes"]), ""],
    ]
    for key in ("elements", "links", "time_splits", "rays", "form_factors"):
        rows.append([key, "{:,}".format(base["counts"][key]),
                     "{:,}".format(doubled["counts"][key]),
                     growth(base["counts"][key], doubled["counts"][key]), ""])
    out.append(table(["space-time", "ACTOR (75 frames)", "ACTOR-150 (150 frames)", "strad",
                      "paper"], rows))
    out.append(
        "\nACTOR-150 (`scenes/actor-150.json`) has the same paths over twice the time, at the "
        "same frame rate. Both are solved in space-time only, each by `strad solve --mode "
        "spacetime` in a process of its own so that the peak memory is the solve's alone (in "
        "the bench, the space-time peak sits on top of the frame-by-frame solve's heap), %d "
        "times, the fastest kept: on this shared machine one solve's time varies by tens of "
        "percent, whereas the rays and form factors (the work) do not vary. The "
        "frame-by-frame cost of 150 frames is twice that of 75 by construction, and solving it "
        "would take longer than the rest of the job. Peak memory is mostly what every solve "
        "holds whatever its hierarchy (libraries, the scene's Embree BVH, thread arenas: "
        "compare the frame-by-frame peak in section 1), so the hierarchy bytes measure the "
        "hierarchy's growth.\n" % DOUBLING_RUNS)
    return out


def section_indirect(reports, benches):
    out = ["\n## 5. Time of the indirect lighting\n\n"]
    out.append(
        "Indirect time = total time of the full solve (the bench's) minus the total time of a "
        "*direct-only* solve: the same solve stopped after its second iteration (`strad solve "
        "SCENE --mode M --max-iterations 2`; iteration 1 sets B = E, iteration 2 refines the "
        "emitters' links and gathers the direct light). The direct-only solves run in "
        "processes of their own, after the benches. In space-time most of the time is the "
        "first refinement of the emitters' links, so its indirect time is a small difference "
        "of two larger times measured in different runs: its ratio is noisy.\n\n")
    rows = []
    for scene, r in benches:
        direct = {m: load(direct_path(reports, scene, m)) for m in ("static", "spacetime")}
        if None in direct.values():
            rows.append([scene.upper(), "not run", "", "", "", "", "", ""])
            continue
        total = {m: r[m]["timing"]["total_s"] for m in direct}
        first = {m: direct[m]["timing"]["total_s"] for m in direct}
        indirect = {m: total[m] - first[m] for m in direct}
        ratio = (indirect["static"] / indirect["spacetime"]
                 if indirect["spacetime"] > 0 else float("nan"))
        rows.append([scene.upper(), seconds(first["static"]), seconds(first["spacetime"]),
                     "%.2fx" % (first["static"] / first["spacetime"]),
                     seconds(indirect["static"]), seconds(indirect["spacetime"]),
                     "%.2fx" % ratio, "%dx" % PAPER[scene]["indirect_speedup"]])
    out.append(table(["scene", "direct-only f-b-f", "direct-only s-t", "direct speedup",
                      "indirect f-b-f", "indirect s-t", "indirect speedup",
                      "paper indirect speedup"], rows))
    return out


def section_table1(lifetimes, figures):
    out = ["\n## 6. Table 1: energy carried by links valid over the whole animation\n\n"]
    if not lifetimes:
        return out + ["No lifetimes report found.\n"]
    rows = []
    for scene, r in lifetimes:
        p, t = PAPER[scene], r["table1"]
        rows.append([scene.upper(), "%.1f %%" % p["direct_constant"],
                     percent(t["direct_constant_fraction"]), "%.1f %%" % p["indirect_constant"],
                     percent(t["indirect_constant_fraction"]),
                     "%.2f" % r["coherence_bound"] if r["coherence_bound"] else "n/a",
                     "{:,}".format(r["totals"]["link_frames"]), "{:,}".format(r["totals"]["runs"])])
    out.append(table(["scene", "direct, paper", "direct, strad", "indirect, paper",
                      "indirect, strad", "coherence bound", "links x frames", "validity runs"],
                     rows))
    thresholds = sorted({r["energy_threshold"] for _, r in lifetimes})
    out.append(
        "\nEvery frame is solved on its own (frame by frame); a link is the same across frames "
        "while it joins the same two elements and its energy (A_r F B_s) stays within the energy "
        "threshold, here **%s** relative, of its value at the first frame of its run. Direct "
        "links are those whose sender emits. The coherence bound is the links summed over the "
        "frames divided by the number of distinct validity runs: how much any method that "
        "computes each run once could save on link computations.\n" % (
            ", ".join("%g" % (100 * x) + " %" for x in thresholds)))
    sensitive = [(scene, r) for scene, r in lifetimes if r.get("sensitivity")]
    if not sensitive:
        return out
    out.append(
        "\n### Sensitivity to the energy threshold\n\n"
        "The paper does not give its threshold. `strad lifetimes --energy-threshold LIST` "
        "computes every threshold from one set of frame solves (the link energies are recorded "
        "once). The dotted lines mark where strad's share meets the paper's.\n\n")
    if figures.available():
        out.append("![Table 1 against the threshold](%s)\n\n" %
                   figures.table1_sensitivity(sensitive))
    rows = []
    for scene, r in sensitive:
        entries = r["sensitivity"]
        for kind in ("direct", "indirect"):
            meets = threshold_meeting(entries, kind, PAPER[scene][kind + "_constant"] / 100)
            rows.append([scene.upper(), kind, "%.1f %%" % PAPER[scene][kind + "_constant"]] +
                        [percent(e["table1"][kind + "_constant_fraction"]) for e in entries] +
                        ["%.3g %%" % (100 * meets) if meets is not None
                         else never_meets(entries, kind, PAPER[scene][kind + "_constant"] / 100)])
    header = ["scene", "links", "paper"] + ["%g %%" % (100 * e["energy_threshold"])
                                            for e in sensitive[0][1]["sensitivity"]]
    out.append(table(header + ["strad meets the paper at"], rows))
    return out


def section_figures(figures, benches, lifetimes):
    out = ["\n## 7. Plots\n\n"]
    if not figures.available():
        return out + ["Not drawn: matplotlib is missing (Debian package python3-matplotlib).\n"]
    if lifetimes:
        out.append("Fig. 2: energy against the number of frames a link stays valid (runs over "
                   "the whole animation, Table 1's share, left out as in the paper):\n\n"
                   "![Fig. 2](%s)\n\n" % figures.histograms(lifetimes))
    if benches:
        out.append("Per-frame difference between the modes:\n\n![error](%s)\n\n" %
                   figures.errors(benches))
        out.append("Time and memory of both modes:\n\n![cost](%s)\n" % figures.cost(benches))
    return out


def section_frames(reports, benches):
    out = ["\n## 8. Representative frames (the paper's Fig. 4)\n\n"]
    out.append("Left to right: frame by frame, space-time, and their absolute difference "
               "(times 4, before the same exposure), rendered with `strad render "
               "--side-by-side --smooth` at 320 x 240. The frames are where the modes differ "
               "most and one from the middle of the animation.\n\n")
    found = False
    for scene, r in benches:
        errors = r["comparison"]["error"]["per_frame"]
        for frame in range(r["frames"]):
            path = frame_path(reports, scene, frame)
            if os.path.exists(path):
                found = True
                out.append("%s, frame %d (difference %s):\n\n![%s frame %d](%s)\n\n" % (
                    scene.upper(), frame, percent(errors[frame]), scene, frame,
                    os.path.relpath(path, reports)))
    if not found:
        out.append("Not rendered.\n")
    return out


def section_files(reports, wall_time):
    out = ["\n## 9. The reports\n\n"]
    names = []
    for root, _, files in os.walk(reports):
        runs = [name for name in files if name.endswith(".json")]
        folder = os.path.relpath(root, reports)
        # A sweep's runs, one report a solve, are listed as their folder.
        if os.path.dirname(folder) == "sweeps" and runs:
            names.append("%s/ (%d solve reports, one a run)" % (folder, len(runs)))
            continue
        names += [os.path.relpath(os.path.join(root, name), reports) for name in sorted(runs)]
    out.append("All under `%s/` (strad-report/1, strad-reference/1 and strad-sweep/1 JSON, keys "
               "described in ../shared/SPEC.md, docs/spec-changes-issue7.md and "
               "each report's `definitions`):\n\n" % reports)
    out += ["- `%s`\n" % name for name in sorted(names)]
    if wall_time is not None:
        out.append("\nThe run of the workflow that wrote this report (`bash scripts/reproduce.sh`) "
                   "took %d s up to it, build included (a rerun redoes only the jobs whose inputs "
                   "changed, so only a run from a clean clone times the whole main job).\n"
                   % wall_time)
    return out


def write_report(reports, wall_time):
    benches = [(s, r) for s in SCENES for r in [load(bench_path(reports, s))] if r]
    lifetimes = [(s, r) for s in SCENES for r in [load(lifetimes_path(reports, s))] if r]
    sweeps = [(s, r) for s in SCENES for r in [load(sweep_path(reports, s))] if r]
    oracle_sweeps = [(s, r) for s in ORACLE_SCENES for r in [load(sweep_path(reports, s))] if r]
    figures = Figures(reports)
    parts = ["# strad against Damez & Sillion, \"Space-Time Hierarchical Radiosity\" (1999)\n\n",
             "Generated by `scripts/paper_report.py` from the reports of the workflow "
             "(`scripts/reproduce.sh`). Paper figures are quoted from its section 4 and Table "
             "1.\n\n"]
    parts += section_trade(sweeps, figures)
    parts += section_oracles(oracle_sweeps, figures)
    parts += section_results(benches)
    parts += section_doubling(reports)
    parts += section_indirect(reports, benches)
    parts += section_table1(lifetimes, figures)
    parts += section_figures(figures, benches, lifetimes)
    parts += section_frames(reports, benches)
    parts += section_files(reports, wall_time)
    path = os.path.join(reports, "paper.md")
    with open(path + ".tmp", "w") as f:
        f.write("".join(parts))
    os.replace(path + ".tmp", path)
    return path


def summary(paths):
    """The sweeps' equal-error speedups, the bench reports' same-settings speedups and the
    lifetimes reports' Table 1 beside the paper's, as text (a report's kind is its format or
    "mode"); missing files are skipped (a dry run writes none)."""
    reports = [r for r in (load(path) for path in paths) if r]
    sweeps = [r for r in reports if r["format"] == "strad-sweep/1"]
    benches = [r for r in reports if r.get("mode") == "bench"]
    lifetimes = [r for r in reports if r.get("mode") == "lifetimes"]
    actor, light = PAPER["actor"], PAPER["light"]
    lines = ["Equal-error speedups against converged references (paper, at its own accuracy: "
             "ACTOR %gx, LIGHT %gx):" % (actor["speedup"], light["speedup"])]
    for r in sweeps:
        for entry in r["equal_error_speedup"]:
            lines.append("%-8s at %5.1f %% error%s: %s" % (
                r["scene"], 100 * entry["error"],
                " (frame by frame's default)" if entry["level"] == "static default" else "",
                "%.2fx (%.1f s / %.1f s)%s" % (entry["speedup"], entry["static_s"],
                                               entry["spacetime_s"], oracle_of(entry))
                if "speedup" in entry else "not reached by " + " and ".join(entry["unreached"])))
        lines.append("%-8s reference self-error %.1f %%" % (
            r["scene"], 100 * r["reference"]["self_error"]))
    lines += ["", "Both modes, same settings (paper: ACTOR %gx faster at %gx memory, LIGHT %gx at "
             "%gx):" % (actor["speedup"], actor["memory_ratio"], light["speedup"],
                        light["memory_ratio"]),
             "%-8s %10s %10s %8s %8s %10s %10s %7s %7s" % (
                 "scene", "static s", "s-t s", "speedup", "memory", "hierarchy", "max err",
                 "tsplits", "pushdn")]
    for r in benches:
        c, st = r["comparison"], r["spacetime"]
        lines.append("%-8s %10.1f %10.1f %7.2fx %7.2fx %9.2fx %9.2f%% %7d %7d" % (
            r["scene"], r["static"]["timing"]["total_s"], st["timing"]["total_s"], c["speedup"],
            c["memory_ratio"], c["hierarchy_ratio"], 100 * c["error"]["max_rel_rms"],
            st["counts"]["time_splits"], st["counts"]["pushdowns"]))
    lines += ["", "Table 1, energy constant over the whole animation (paper: ACTOR %.1f %% / "
              "%.1f %%," % (actor["direct_constant"], actor["indirect_constant"]),
              "LIGHT %.1f %% / %.1f %%):" % (light["direct_constant"], light["indirect_constant"])]
    for r in lifetimes:
        t = r["table1"]
        lines.append("%-8s direct %5.1f %%  indirect %5.1f %%  coherence bound %.2f" % (
            r["scene"], 100 * (t["direct_constant_fraction"] or 0),
            100 * (t["indirect_constant_fraction"] or 0), r["coherence_bound"]))
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reports", default="reports", help="the reports' directory")
    parser.add_argument("--wall-time", type=int,
                        help="seconds the main job took so far (default: since "
                             "$STRAD_WORKFLOW_START, when set)")
    parser.add_argument("--pick-frames", metavar="BENCH_REPORT",
                        help="print the frames to render for this bench report and exit")
    parser.add_argument("--summary", nargs="+", metavar="REPORT",
                        help="print these sweep, bench and lifetimes reports beside the paper "
                             "and exit")
    args = parser.parse_args()
    if args.pick_frames:
        print(",".join(str(k) for k in pick_frames(load(args.pick_frames))))
        return 0
    if args.summary:
        print(summary(args.summary))
        return 0
    wall_time = args.wall_time
    if wall_time is None and os.environ.get("STRAD_WORKFLOW_START"):
        wall_time = int(time.time()) - int(os.environ["STRAD_WORKFLOW_START"])
    print(write_report(args.reports, wall_time))
    return 0


if __name__ == "__main__":
    sys.exit(main())

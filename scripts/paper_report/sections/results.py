"""Section 3: both modes on the paper's scenes, from the benches, beside the paper's results."""

from ..paper import PAPER
from ..text import count, mean_max, megabytes, seconds, table

TIME_AND_MEMORY_NOTE = (
    "Time is the whole solve of the 75 frames (`strad bench`, each mode in a process of its "
    "own, both forked before either solves); memory is each process's peak resident set size "
    "(VmHWM): the frame-by-frame solution holds one frame at a time, as the paper's does. "
    "The difference per frame is the relative RMS difference, area-weighted over all "
    "surfaces on a common evaluation grid, between the space-time and the frame-by-frame "
    "radiosity at that frame (`comparison.error`). The paper ran on a 195 MHz R10000; "
    "strad on %s (%d cores).\n")

HIERARCHY_INTRODUCTION = (
    "\nThe solver's own bytes (elements and links held, peak; `memory.hierarchy_bytes`), "
    "the difference per frame over the non-emitting faces only "
    "(`comparison.reflector_error`: the emitters' radiosity dominates the norm of the "
    "all-surface one) and the difference of each object's mean radiosity "
    "(`comparison.object_error`):\n\n")

TIMING_NOTE = (
    "\nRefinement includes the visibility and form factors of the links it creates "
    "(their times summed over the worker threads, so they can exceed refine's wall "
    "time); total = refine + gather + push-pull. The refine overhead is refinement "
    "outside visibility and form factors, per worker thread: refine - (visibility + "
    "form factors) / threads (bookkeeping, splits, and threads idle beside serial "
    "parts).\n")

COUNTS = ("elements", "links", "space_splits", "time_splits", "pushdowns", "iterations", "rays",
          "form_factors")
MODES = ("static", "spacetime")


def section_results(benches):
    if not benches:
        return ["\n## 3. Both modes (the paper's section 4 results)\n\nNo bench report found.\n"]
    machine = benches[0][1]["run"]["machine"]
    return ["\n## 3. Both modes, %s (the paper's section 4 results)\n\n" % (
                "same settings" if same_settings(benches) else "each at its defaults"),
            paper_table(benches),
            settings_note(benches) + TIME_AND_MEMORY_NOTE % (machine["cpu_model"],
                                                             machine["cores"]),
            HIERARCHY_INTRODUCTION, hierarchy_table(benches), memory_by_kind(benches),
            "\n### Counts (frame by frame: summed over the 75 frames)\n\n", counts_table(benches),
            "\n### Where the time goes (s)\n\n", timing_table(benches), TIMING_NOTE]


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
                for m in MODES))


def paper_row(scene):
    p = PAPER[scene]
    return [scene.upper(), "paper", "%d s (%.1f s x %d)" % (
        p["static_s"], p["static_per_frame_s"], p["frames"]), "%d s" % p["spacetime_s"],
        "%.2fx" % p["speedup"], "%g MB" % p["static_mb"], "%g MB" % p["spacetime_mb"],
        "%gx" % p["memory_ratio"], "\"almost identical\""]


def strad_row(scene, r):
    s, t, c = r["static"], r["spacetime"], r["comparison"]
    frames = r["frames"]
    return [scene.upper(), "strad", "%s (%s x %d)" % (
        seconds(s["timing"]["total_s"]), seconds(s["timing"]["total_s"] / frames), frames),
        seconds(t["timing"]["total_s"]), "%.2fx" % c["speedup"],
        megabytes(s["memory"]["peak_rss_bytes"]), megabytes(t["memory"]["peak_rss_bytes"]),
        "%.2fx" % c["memory_ratio"], mean_max(c["error"])]


def paper_table(benches):
    rows = [row for scene, r in benches for row in (paper_row(scene), strad_row(scene, r))]
    return table(["scene", "", "frame by frame", "space-time", "speedup", "memory, f-b-f",
                  "memory, s-t", "memory ratio", "difference per frame"], rows)


def hierarchy_table(benches):
    rows = []
    for scene, r in benches:
        c = r["comparison"]
        reflector = c.get("reflector_error")
        rows.append([scene.upper(), "%.2fx" % c["hierarchy_ratio"],
                     "%s / %s" % (megabytes(r["static"]["memory"]["hierarchy_bytes"]),
                                  megabytes(r["spacetime"]["memory"]["hierarchy_bytes"])),
                     mean_max(reflector) if reflector else "n/a", mean_max(c["object_error"])])
    return table(["scene", "hierarchy ratio", "f-b-f / s-t hierarchy",
                  "difference, non-emitting faces", "object mean radiosity difference"], rows)


BY_KIND_NOTE = (
    "\nThe solver's bytes by kind, when they peaked (`memory.hierarchy_bytes_by_kind`; frame by "
    "frame: at its costliest frame), and the frame estimates space-time keeps between "
    "refinement rounds beside them (`memory.sample_memo_bytes`). Solve scratch is GMRES's "
    "vectors while it runs. The visibility structures are what Embree counts for the BVHs over "
    "every frame, which both modes share (`memory.visibility_bytes`).\n\n")


def memory_by_kind(benches):
    """The table of memory by kind, both modes of each bench; nothing for benches before it."""
    kinds = [r[mode]["memory"].get("hierarchy_bytes_by_kind") for _, r in benches for mode in MODES]
    if not all(kinds):
        return ""
    columns = ["%s %s" % (scene.upper(), "f-b-f" if mode == "static" else "s-t")
               for scene, _ in benches for mode in MODES]
    rows = [[key.replace("_", " ")] + [megabytes(k[key]) for k in kinds]
            for key in sorted(kinds[0]) if any(k[key] for k in kinds)]
    for name, key in (("frame sample memo", "sample_memo_bytes"),
                      ("visibility structures", "visibility_bytes")):
        rows.append([name] + [megabytes(r[mode]["memory"].get(key, 0))
                              for _, r in benches for mode in MODES])
    return BY_KIND_NOTE + table(["kind"] + columns, rows)


def counts_table(benches):
    rows = [[scene.upper(), mode] + [count(r[mode]["counts"][k]) for k in COUNTS]
            for scene, r in benches for mode in MODES]
    return table(["scene", "mode"] + list(COUNTS), rows)


def timing_row(scene, mode, solution):
    t = solution["timing"]
    work = solution.get("work")
    return [scene.upper(), mode, "%.2f" % t["total_s"], "%.2f" % t["refine_s"],
            "%.2f" % t["visibility_s"], "%.2f" % t["form_factor_s"],
            "%.2f" % t["refine_overhead_s"] if "refine_overhead_s" in t else "n/a",
            "%.2f" % t["gather_s"], "%.2f" % t["push_pull_s"],
            "%.2f" % work["modelled_s"] if work else "n/a"]


def timing_table(benches):
    rows = [timing_row(scene, mode, r[mode]) for scene, r in benches for mode in MODES]
    return table(["scene", "mode", "total", "refine", "of which visibility",
                  "of which form factors", "refine overhead", "gather", "push-pull",
                  "modelled work (one thread)"], rows)

"""Section 2: the refinement oracles compared, each on its own front and at the same settings."""

from ..figures.sweeps import oracle_fronts
from ..fronts import fronts_by_oracle
from ..text import count, jump, megabytes, percent, seconds, speedup_cell, table, variant

INTRODUCTION = (
    "The space-time oracles swept (%s of `strad --help`'s, docs/oracles.md; the workflow's "
    "`full` profile sweeps all) against the same frame-by-frame runs and the same converged "
    "reference, as in section 1, the BF oracles under both time bases (`+linear`: "
    "`--time-basis linear`, docs/formulation.md, section 8). "
    "The speedup of each is read off its own front (`equal_error_speedup_by_oracle`). The "
    "temporal jump is what pops where a point's time leaf changes (the whole change between "
    "frames, frame by frame), relative to the reference, mean over the reference frames.\n\n")

NOTE = (
    "BLOCKER-BLINK's shadow lasts frame 10 only, a reference frame: an oracle that misses "
    "it, or spreads it into its neighbours, shows there as a large max error. Pushdowns are "
    "the links moved down to children of an element already split the other way "
    "(docs/oracles.md, \"Competing subdivisions\").\n")


def section_oracles(sweeps, figures):
    out = ["\n## 2. Refinement oracles compared\n\n"]
    sweeps = [(s, r) for s, r in sweeps if r.get("equal_error_speedup_by_oracle")]
    if not sweeps:
        return out + ["No sweep with several space-time oracles found.\n"]
    oracles = sorted({r["settings"]["oracle"] for _, sweep in sweeps for r in sweep["runs"]
                      if r["mode"] == "spacetime"})
    out.append(INTRODUCTION % ", ".join("`%s`" % o for o in oracles))
    if figures.available():
        out.append("![Each oracle's front](%s)\n\n" % oracle_fronts(figures, sweeps))
    out.append("### Equal-error speedup over frame by frame, per oracle\n\n")
    out.append(speedups_table(sweeps))
    out.append("### Each oracle at the same settings\n\n")
    out.append(same_settings_table(sweeps))
    out.append(NOTE)
    return out


def speedups_table(sweeps):
    rows = []
    for scene, sweep in sweeps:
        for oracle, entries in sorted(sweep["equal_error_speedup_by_oracle"].items()):
            cells = ["%s at %s" % (speedup_cell(entry).strip("*"), percent(entry["error"]))
                     for entry in entries]
            rows.append([scene, oracle, "; ".join(cells)])
    return table(["scene", "oracle", "speedup at error (first: frame by frame's default "
                  "run, where swept)"], rows)


def compared_settings(sweep):
    """The eps and min area the oracles are compared at: space-time's default run's, else its
    first run's."""
    runs = sweep["runs"]
    default = sweep["default_runs"].get("spacetime")
    if default is not None:
        return runs[default]["settings"]
    return next(r["settings"] for r in runs if r["mode"] == "spacetime")


def oracle_runs_at(sweep, settings):
    """The space-time runs at `settings`' eps and min area, one per oracle."""
    return [(i, r) for i, r in enumerate(sweep["runs"])
            if r["mode"] == "spacetime" and r["settings"]["eps"] == settings["eps"]
            and r["settings"]["min_area"] == settings["min_area"]]


def oracle_row(scene, r, on_front):
    c, settings = r["counts"], r["settings"]
    return [scene, variant(settings),
            "eps %g, min area %g" % (settings["eps"], settings["min_area"]),
            seconds(r["timing"]["total_s"]), percent(r["error"]["max_rel_rms"]),
            percent(r["flicker"]), jump(r), count(c["links"]), count(c["time_splits"]),
            count(c["pushdowns"]), megabytes(r["memory"]["hierarchy_bytes"]),
            "yes" if on_front else ""]


def same_settings_table(sweeps):
    rows = []
    for scene, sweep in sweeps:
        fronts = fronts_by_oracle(sweep)
        for i, r in oracle_runs_at(sweep, compared_settings(sweep)):
            rows.append(oracle_row(scene, r, i in fronts.get(variant(r["settings"]), ())))
    return table(["scene", "oracle", "settings", "time", "error, max", "flicker",
                  "temporal jump", "links",
                  "time splits", "pushdowns", "elements + links", "on its front"], rows)

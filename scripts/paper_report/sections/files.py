"""Section 9: the list of the reports, and how long the workflow took to write them."""

import os

KEYS = ("All under `%s/` (strad-report/1, strad-reference/1 and strad-sweep/1 JSON, keys "
        "described in ../shared/SPEC.md, docs/spec-extensions.md and each report's "
        "`definitions`):\n\n")

WALL_TIME = (
    "\nThe run of the workflow that wrote this report (`bash scripts/reproduce.sh`) "
    "took %d s up to it, build included (a rerun redoes only the jobs whose inputs "
    "changed, so only a run from a clean clone times the whole main job).\n")


def report_names(reports):
    """The JSON files under REPORTS, relative to it; a sweep's runs, one report a solve, as
    their folder."""
    names = []
    for root, _, files in os.walk(reports):
        runs = [name for name in files if name.endswith(".json")]
        folder = os.path.relpath(root, reports)
        if os.path.dirname(folder) == "sweeps" and runs:
            names.append("%s/ (%d solve reports, one a run)" % (folder, len(runs)))
            continue
        names += [os.path.relpath(os.path.join(root, name), reports) for name in sorted(runs)]
    return sorted(names)


def section_files(reports, wall_time):
    out = ["\n## 9. The reports\n\n", KEYS % reports]
    out += ["- `%s`\n" % name for name in report_names(reports)]
    if wall_time is not None:
        out.append(WALL_TIME % wall_time)
    return out

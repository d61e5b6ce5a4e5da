"""Section 5: the time of the indirect lighting, the full solve's after its direct light's."""

from ..paper import PAPER
from ..text import seconds, table

INTRODUCTION = (
    "Indirect time = total time of the full solve (the bench's) minus its *direct-only* time "
    "(`timing.direct_s`): the solve up to the end of its second iteration (iteration 1 sets "
    "B = E, iteration 2 refines the emitters' links and gathers the direct light), what the "
    "same solve stopped there (`--max-iterations 2`) takes. In space-time most of the time is "
    "the first refinement of the emitters' links, so its indirect time is a small difference "
    "of two larger times: its ratio is noisy.\n\n")

MODES = ("static", "spacetime")


def section_indirect(reports, benches):
    out = ["\n## 5. Time of the indirect lighting\n\n", INTRODUCTION]
    rows = [indirect_row(scene, r) for scene, r in benches]
    out.append(table(["scene", "direct-only f-b-f", "direct-only s-t", "direct speedup",
                      "indirect f-b-f", "indirect s-t", "indirect speedup",
                      "paper indirect speedup"], rows))
    return out


def indirect_row(scene, bench):
    """A bench from before solves timed their direct light has no direct_s: "not run"."""
    if any("direct_s" not in bench[m]["timing"] for m in MODES):
        return [scene.upper(), "not run", "", "", "", "", "", ""]
    first = {m: bench[m]["timing"]["direct_s"] for m in MODES}
    indirect = {m: bench[m]["timing"]["total_s"] - first[m] for m in MODES}
    ratio = (indirect["static"] / indirect["spacetime"]
             if indirect["spacetime"] > 0 else float("nan"))
    return [scene.upper(), seconds(first["static"]), seconds(first["spacetime"]),
            "%.2fx" % (first["static"] / first["spacetime"]),
            seconds(indirect["static"]), seconds(indirect["spacetime"]),
            "%.2fx" % ratio, "%dx" % PAPER[scene]["indirect_speedup"]]

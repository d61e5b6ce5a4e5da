"""Section 5: the time of the indirect lighting, the full solve's minus a direct-only solve's."""

from ..paper import PAPER
from ..reports import direct_path, load
from ..text import seconds, table

INTRODUCTION = (
    "Indirect time = total time of the full solve (the bench's) minus the total time of a "
    "*direct-only* solve: the same solve stopped after its second iteration (`strad solve "
    "SCENE --mode M --max-iterations 2`; iteration 1 sets B = E, iteration 2 refines the "
    "emitters' links and gathers the direct light). The direct-only solves run in "
    "processes of their own, after the benches. In space-time most of the time is the "
    "first refinement of the emitters' links, so its indirect time is a small difference "
    "of two larger times measured in different runs: its ratio is noisy.\n\n")

MODES = ("static", "spacetime")


def section_indirect(reports, benches):
    out = ["\n## 5. Time of the indirect lighting\n\n", INTRODUCTION]
    rows = [indirect_row(reports, scene, r) for scene, r in benches]
    out.append(table(["scene", "direct-only f-b-f", "direct-only s-t", "direct speedup",
                      "indirect f-b-f", "indirect s-t", "indirect speedup",
                      "paper indirect speedup"], rows))
    return out


def indirect_row(reports, scene, bench):
    direct = {m: load(direct_path(reports, scene, m)) for m in MODES}
    if None in direct.values():
        return [scene.upper(), "not run", "", "", "", "", "", ""]
    first = {m: direct[m]["timing"]["total_s"] for m in MODES}
    indirect = {m: bench[m]["timing"]["total_s"] - first[m] for m in MODES}
    ratio = (indirect["static"] / indirect["spacetime"]
             if indirect["spacetime"] > 0 else float("nan"))
    return [scene.upper(), seconds(first["static"]), seconds(first["spacetime"]),
            "%.2fx" % (first["static"] / first["spacetime"]),
            seconds(indirect["static"]), seconds(indirect["spacetime"]),
            "%.2fx" % ratio, "%dx" % PAPER[scene]["indirect_speedup"]]

"""Section 6: Table 1, the energy on links valid over the whole animation, and its sensitivity
to the energy threshold."""

from ..figures.lifetimes import table1_sensitivity
from ..shares import constant_fraction, threshold_meeting
from ..paper import PAPER
from ..text import count, percent, table

DEFINITION = (
    "\nEvery frame is solved on its own (frame by frame); a link is the same across frames "
    "while it joins the same two elements and its energy (A_r F B_s) stays within the energy "
    "threshold, here **%s** relative, of its value at the first frame of its run. Direct "
    "links are those whose sender emits. The coherence bound is the links summed over the "
    "frames divided by the number of distinct validity runs: how much any method that "
    "computes each run once could save on link computations.\n")

SENSITIVITY_INTRODUCTION = (
    "\n### Sensitivity to the energy threshold\n\n"
    "The paper does not give its threshold. `strad lifetimes --energy-threshold LIST` "
    "computes every threshold from one set of frame solves (the link energies are recorded "
    "once). The dotted lines mark where strad's share meets the paper's.\n\n")

KINDS = ("direct", "indirect")


def section_table1(lifetimes, figures):
    out = ["\n## 6. Table 1: energy carried by links valid over the whole animation\n\n"]
    if not lifetimes:
        return out + ["No lifetimes report found.\n"]
    out.append(table1_table(lifetimes))
    thresholds = sorted({r["energy_threshold"] for _, r in lifetimes})
    out.append(DEFINITION % ", ".join("%g" % (100 * x) + " %" for x in thresholds))
    sensitive = [(scene, r) for scene, r in lifetimes if r.get("sensitivity")]
    if not sensitive:
        return out
    out.append(SENSITIVITY_INTRODUCTION)
    if figures.available():
        out.append("![Table 1 against the threshold](%s)\n\n" %
                   table1_sensitivity(figures, sensitive))
    out.append(sensitivity_table(sensitive))
    return out


def table1_table(lifetimes):
    rows = []
    for scene, r in lifetimes:
        p = PAPER[scene]
        rows.append([scene.upper(), "%.1f %%" % p["direct_constant"],
                     percent(constant_fraction(r, "direct")), "%.1f %%" % p["indirect_constant"],
                     percent(constant_fraction(r, "indirect")),
                     "%.2f" % r["coherence_bound"] if r["coherence_bound"] else "n/a",
                     count(r["totals"]["link_frames"]), count(r["totals"]["runs"])])
    return table(["scene", "direct, paper", "direct, strad", "indirect, paper",
                  "indirect, strad", "coherence bound", "links x frames", "validity runs"], rows)


def never_meets(entries, kind, target):
    """Where strad's share stays when no threshold brings it to the paper's."""
    known = [f for f in (constant_fraction(e, kind) for e in entries) if f is not None]
    if not known:
        return "n/a"
    side = "above" if min(known) > target else "below"
    closest = min(known, key=lambda f: abs(f - target))
    return "%s at every threshold (closest %s)" % (side, percent(closest))


def sensitivity_row(scene, entries, kind):
    paper = PAPER[scene][kind + "_constant"]
    meets = threshold_meeting(entries, kind, paper / 100)
    return ([scene.upper(), kind, "%.1f %%" % paper] +
            [percent(constant_fraction(e, kind)) for e in entries] +
            ["%.3g %%" % (100 * meets) if meets is not None
             else never_meets(entries, kind, paper / 100)])


def sensitivity_table(sensitive):
    rows = [sensitivity_row(scene, r["sensitivity"], kind)
            for scene, r in sensitive for kind in KINDS]
    header = ["scene", "links", "paper"] + ["%g %%" % (100 * e["energy_threshold"])
                                            for e in sensitive[0][1]["sensitivity"]]
    return table(header + ["strad meets the paper at"], rows)

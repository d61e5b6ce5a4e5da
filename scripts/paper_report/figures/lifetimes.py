"""The lifetimes' plots: Fig. 2's histograms and Table 1 against the energy threshold."""

from ..shares import constant_fraction, threshold_meeting
from ..paper import PAPER
from ..text import percent

COLORS = {"direct": "tab:orange", "indirect": "tab:blue"}


def histogram(ax, scene, report, kind):
    """One scene's histogram of one kind of link, in % of that kind's energy."""
    frames = report["frames"]
    pairs = [(n, e) for n, e in report["histogram"][kind] if n < frames]
    # The histogram holds average power per frame; the totals, power summed over the frames.
    total = report["totals"][kind]["energy"] / frames
    ax.bar([n for n, _ in pairs], [100 * e / total for _, e in pairs], width=1.0,
           color=COLORS[kind])
    ax.set_xlim(0, frames)
    ax.set_xlabel("frames a link stays valid")
    ax.set_ylabel("%% of the %s energy" % kind)
    ax.set_title("%s, %s links (valid over all %d frames: %s, not shown)" % (
        scene.upper(), kind, frames, percent(constant_fraction(report, kind))), fontsize=9)


def histograms(figures, lifetimes):
    """Fig. 2: energy against the number of frames a link stays valid, runs over the whole
    animation left out as in the paper (they are Table 1's share)."""
    figure, axes = figures.plt.subplots(len(lifetimes), 2, figsize=(10, 3.2 * len(lifetimes)),
                                        squeeze=False)
    for row, (scene, report) in enumerate(lifetimes):
        for column, kind in enumerate(("direct", "indirect")):
            histogram(axes[row][column], scene, report, kind)
    return figures.save(figure, "fig2-lifetime-histograms.png")


def sensitivity(ax, scene, entries, kind):
    """strad's share of one kind against the threshold, the paper's as a line, and where they
    meet."""
    color = COLORS[kind]
    thresholds = [100 * e["energy_threshold"] for e in entries]
    fractions = [100 * (constant_fraction(e, kind) or 0) for e in entries]
    ax.plot(thresholds, fractions, "-o", color=color, label="strad, " + kind)
    paper = PAPER[scene][kind + "_constant"]
    ax.axhline(paper, color=color, ls="--", label="paper, %s (%.1f %%)" % (kind, paper))
    meets = threshold_meeting(entries, kind, paper / 100)
    if meets is not None:
        ax.axvline(100 * meets, color=color, ls=":")


def table1_sensitivity(figures, lifetimes):
    """Table 1's constant fractions against the energy threshold, the paper's as lines."""
    figure, panels = figures.scene_panels(lifetimes, 3.6)
    for ax, (scene, report) in panels:
        for kind in ("direct", "indirect"):
            sensitivity(ax, scene, report.get("sensitivity", []), kind)
        ax.set_xscale("log")
        figures.finish_panel(ax, scene, "energy threshold (%)",
                             "energy on links valid all animation (%)")
    return figures.save(figure, "table1-sensitivity.png")

"""Section 7: the plots of the lifetimes and benches (Fig. 2, the modes' difference, their cost)."""

from ..figures.bench import cost, errors
from ..figures.lifetimes import histograms


def section_plots(figures, benches, lifetimes):
    out = ["\n## 7. Plots\n\n"]
    if not figures.available():
        return out + ["Not drawn: matplotlib is missing (Debian package python3-matplotlib).\n"]
    if lifetimes:
        out.append("Fig. 2: energy against the number of frames a link stays valid (runs over "
                   "the whole animation, Table 1's share, left out as in the paper):\n\n"
                   "![Fig. 2](%s)\n\n" % histograms(figures, lifetimes))
    if benches:
        out.append("Per-frame difference between the modes:\n\n![error](%s)\n\n" %
                   errors(figures, benches))
        out.append("Time and memory of both modes:\n\n![cost](%s)\n" % cost(figures, benches))
    return out

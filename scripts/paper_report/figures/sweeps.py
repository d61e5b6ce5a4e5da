"""The sweeps' plots: every run's time against its error, and each oracle's front."""

from ..fronts import pooled_front
from ..text import mode_name


def error_and_time(runs, indices):
    """The max errors (%) and times (s) of the runs at these indices."""
    return ([100 * runs[i]["error"]["max_rel_rms"] for i in indices],
            [runs[i]["timing"]["total_s"] for i in indices])


def draw_mode(ax, sweep, mode, color):
    """A mode's runs as points and its pooled front as a line."""
    runs = sweep["runs"]
    mine = [i for i, r in enumerate(runs) if r["mode"] == mode]
    ax.scatter(*error_and_time(runs, mine), color=color, s=18, alpha=0.6)
    ax.plot(*error_and_time(runs, pooled_front(sweep, mode)), "-o", color=color,
            label=mode_name(mode) + " (front)")


def draw_defaults(ax, sweep):
    """Each mode's run at its default settings, circled."""
    for mode, marker in (("static", "s"), ("spacetime", "D")):
        i = sweep["default_runs"].get(mode)
        if i is not None:
            ax.scatter(*error_and_time(sweep["runs"], [i]), marker=marker, s=80,
                       facecolors="none", edgecolors="black", label="%s default" % mode_name(mode))


def pareto(figures, sweeps):
    """Time against max error of every run, each mode's front joined, log-log."""
    figure, panels = figures.scene_panels(sweeps, 4)
    for ax, (scene, sweep) in panels:
        draw_mode(ax, sweep, "static", "tab:gray")
        draw_mode(ax, sweep, "spacetime", "tab:green")
        draw_defaults(ax, sweep)
        ax.axvline(100 * sweep["reference"]["self_error"], color="tab:red", ls=":",
                   label="reference self-error")
        ax.set_xscale("log")
        ax.set_yscale("log")
        # Errors span less than a decade: every tick labelled; times only at the decades.
        ax.xaxis.set_major_formatter(figures.plain_ticks())
        ax.xaxis.set_minor_formatter(figures.plain_ticks())
        ax.yaxis.set_major_formatter(figures.plain_ticks())
        figures.finish_panel(ax, scene, "max error over reference frames (%, non-emitting faces)",
                             "time for the whole animation (s)")
    return figures.save(figure, "pareto.png")


def front_style(front):
    """The label and line style of a front in the oracles' plot; None for the pooled one."""
    if front["mode"] == "static":
        return "frame by frame", {"color": "black", "ls": "--"}
    if len(front["oracles"]) == 1:
        return "space-time, " + front["oracles"][0], {}
    return None


def oracle_fronts(figures, sweeps):
    """Each space-time oracle's front beside frame by frame's, log-log."""
    figure, panels = figures.scene_panels(sweeps, 4)
    for ax, (scene, sweep) in panels:
        for front in sweep["fronts"]:
            style = front_style(front)
            if style:
                label, line = style
                ax.plot(*error_and_time(sweep["runs"], front["runs"]), "-o", label=label,
                        markersize=4, **line)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_major_formatter(figures.plain_ticks())
        ax.yaxis.set_major_formatter(figures.plain_ticks())
        figures.finish_panel(ax, scene, "max error over reference frames (%)", "time (s)")
    return figures.save(figure, "oracle-fronts.png")

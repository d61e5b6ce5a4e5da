"""The benches' plots: the modes' difference per frame, and their time and memory."""

from ..text import MB, mode_name


def errors(figures, benches):
    """The difference between the modes at every frame, over all surfaces and without the
    emitters."""
    figure, ax = figures.plt.subplots(figsize=(8, 3.5))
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
    return figures.save(figure, "error-per-frame.png")


METRICS = (("time (s)", lambda r: r["timing"]["total_s"]),
           ("peak memory (MB)", lambda r: r["memory"]["peak_rss_bytes"] / MB))


def cost(figures, benches):
    """Both modes' time and peak memory, a bar each, per scene."""
    figure, axes = figures.plt.subplots(1, 2, figsize=(10, 3.8))
    positions = range(len(benches))
    for ax, (label, value) in zip(axes, METRICS):
        for offset, mode, color in ((-0.2, "static", "tab:gray"),
                                    (0.2, "spacetime", "tab:green")):
            values = [value(report[mode]) for _, report in benches]
            bars = ax.bar([p + offset for p in positions], values, width=0.4, color=color,
                          label=mode_name(mode))
            ax.bar_label(bars, fmt="%.1f", fontsize=8)
        ax.set_xticks(list(positions))
        ax.set_xticklabels([scene.upper() for scene, _ in benches])
        ax.set_ylabel(label)
        ax.legend()
    axes[0].set_title("whole animation (75 frames)")
    axes[1].set_title("peak resident set size")
    return figures.save(figure, "time-memory.png")

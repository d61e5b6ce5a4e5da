"""The PNG plots under REPORTS/figures: the canvas here, the plots by report kind beside it."""

import os


class Figures:
    """Where the plots go, and matplotlib (Agg) when it is importable."""

    def __init__(self, reports):
        self.directory = os.path.join(reports, "figures")
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            import matplotlib.ticker as ticker
            self.plt = plt
            self.ticker = ticker
        except ImportError:
            self.plt = None

    def available(self):
        return self.plt is not None

    def save(self, figure, name):
        """Writes the figure as figures/NAME and returns that path, relative to REPORTS."""
        os.makedirs(self.directory, exist_ok=True)
        path = os.path.join(self.directory, name)
        figure.tight_layout()
        figure.savefig(path, dpi=100)
        self.plt.close(figure)
        return os.path.join("figures", name)

    def scene_panels(self, reports, height):
        """A figure with one panel per (scene, report), side by side."""
        figure, axes = self.plt.subplots(1, len(reports), figsize=(5.2 * len(reports), height),
                                         squeeze=False)
        return figure, zip(axes[0], reports)

    def plain_ticks(self):
        """A tick formatter that writes the value as is (%g)."""
        return self.ticker.FuncFormatter(lambda value, _: "%g" % value)

    @staticmethod
    def finish_panel(ax, scene, xlabel, ylabel):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(scene.upper())
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)

"""scripts/paper_report on the fixture reports of tests/data/paper_report/.

The fixtures are a small hand-written reports/ folder in the workflow's schema, with only the
keys the program reads: ACTOR has every report (a sweep of 2 frame-by-frame and 4 space-time
runs of two oracles, its reference, a bench, lifetimes at three energy thresholds, the doubling
runs; its bench times its direct light), LIGHT only a bench from before solves did, and no frame is rendered. Each test renders
paper.md from a copy (the program writes paper.md and figures/ into the folder it reads), run as
the workflow runs it, from the folder above reports/, and checks its tables against numbers
derived here from the fixtures. Run from tests/: python3 -m unittest paper_report_test
"""

import glob
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PROGRAM = os.path.join(HERE, "..", "scripts", "paper_report")
FIXTURES = os.path.join(HERE, "data", "paper_report")
WALL_TIME = 1234
MB = 1024 * 1024
FIGURES = ("pareto.png", "oracle-fronts.png", "table1-sensitivity.png",
           "fig2-lifetime-histograms.png", "error-per-frame.png", "time-memory.png")


def fixture(name):
    with open(os.path.join(FIXTURES, name)) as f:
        return json.load(f)


def run(cwd, *args):
    """The program's standard output; fails the test if it fails."""
    done = subprocess.run([sys.executable, PROGRAM, *args], cwd=cwd, capture_output=True,
                          text=True)
    if done.returncode != 0:
        raise AssertionError("paper_report %s failed:\n%s" % (" ".join(args), done.stderr))
    return done.stdout


def seconds(x):
    return "%.1f s" % x if x >= 10 else "%.2f s" % x


def percent(x):
    return "%.1f %%" % (100 * x)


def megabytes(n):
    return "%.1f MB" % (n / MB)


def jump(run):
    """The temporal jump cell: its mean where the run measured it."""
    return percent(run["temporal_jump"]["mean_rel_rms"]) if "temporal_jump" in run else "n/a"


def row(*cells):
    """The start of a Markdown table row with these cells."""
    return "| " + " | ".join(cells) + " |"


def section(paper, number):
    """Section NUMBER of paper.md, its title included."""
    start = paper.index("\n## %d. " % number)
    end = paper.find("\n## ", start + 1)
    return paper[start:end if end >= 0 else len(paper)]


class Rendered(unittest.TestCase):
    """paper.md rendered from a copy of REPORTS in a temporary folder."""

    reports = FIXTURES

    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="paper_report_test.")
        shutil.copytree(cls.reports, os.path.join(cls.work, "reports"))
        cls.output = run(cls.work, "--reports", "reports", "--wall-time", str(WALL_TIME),
                         "--profile", "default")
        with open(os.path.join(cls.work, "reports", "paper.md")) as f:
            cls.paper = f.read()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work)

    def assertRow(self, text, *cells):
        self.assertIn("\n" + row(*cells), text)


class PaperFromFixtures(Rendered):
    def test_prints_the_path_it_wrote(self):
        self.assertEqual(self.output.strip(), os.path.join("reports", "paper.md"))

    def test_equal_error_speedups_quote_the_sweep(self):
        trade = section(self.paper, 1)
        sweep = fixture("sweeps/actor-sweep.json")
        for entry, work in zip(sweep["equal_error_speedup"], sweep["equal_work_speedup"]):
            error = percent(entry["error"])
            if entry["level"] == "static default":
                error += " (frame by frame's default)"
            if "speedup" in entry:
                self.assertRow(trade, "ACTOR", error, seconds(entry["static_s"]),
                               "%s (`%s`)" % (seconds(entry["spacetime_s"]),
                                              entry["spacetime_oracle"]),
                               "**%.2fx**" % entry["speedup"],
                               "**%.2fx** (`%s`)" % (work["speedup"], work["spacetime_oracle"]))
            else:
                self.assertRow(trade, "ACTOR", error, seconds(entry["static_s"]), "not reached",
                               "at least %.1fx" % entry["speedup_at_least"],
                               "at least %.1fx (`%s`)" % (work["speedup_at_least"],
                                                          work["spacetime_oracle"]))

    def test_measured_over_modelled_time_per_mode(self):
        # The fixture's static runs did 0.8 of their time in modelled work, its space-time
        # runs 1.25: measured over modelled, 1.25 and 0.8 in every run.
        self.assertIn("measured over modelled time, per mode over this run's solves: "
                      "frame by frame 1.25 (1.25 to 1.25, 2 solves); "
                      "space-time 0.80 (0.80 to 0.80, 4 solves).", section(self.paper, 1))

    def test_defaults_and_reference(self):
        sweep = fixture("sweeps/actor-sweep.json")
        trade = section(self.paper, 1)
        for mode, name in (("static", "frame by frame"), ("spacetime", "space-time")):
            r = sweep["runs"][sweep["default_runs"][mode]]
            self.assertRow(trade, "ACTOR", name, seconds(r["timing"]["total_s"]),
                           percent(r["error"]["mean_rel_rms"]), percent(r["error"]["p95_rel_rms"]),
                           percent(r["error"]["max_rel_rms"]),
                           percent(r["smooth_error"]["max_rel_rms"]), percent(r["flicker"]))
        info = sweep["reference"]
        reference = fixture(os.path.relpath(info["file"], "reports"))
        frames = info["frames"]
        static_default = sweep["runs"][sweep["default_runs"]["static"]]
        timing = reference["timing"]
        self.assertRow(trade, "ACTOR", "eps %g, min area %g, %s" % (
            info["settings"]["eps"], info["settings"]["min_area"], info["settings"]["oracle"]),
            "%d (stride %d)" % (len(frames), frames[1] - frames[0]), percent(info["self_error"]),
            percent(reference["self_error"]["convergence"]["estimated_max_rel_rms"]),
            "%.2f" % reference["self_error"]["convergence"]["order"],
            "%.1fx" % (static_default["error"]["max_rel_rms"] / info["self_error"]), "n/a",
            seconds(timing["total_s"] + timing["coarser_s"] + timing["coarsest_s"]))

    def test_a_path_traced_reference_and_its_cross_check(self):
        sys.path.insert(0, os.path.dirname(PROGRAM))
        from paper_report.sections.trade import describe_reference, reference_cells
        traced = {"self_error": {"max_rel_rms": 0.011, "error": {}},
                  "timing": {"total_s": 300.0},
                  "cross_check": {"difference": {"max_rel_rms": 0.114},
                                  "smooth_difference": {"max_rel_rms": 0.102}}}
        self.assertEqual(reference_cells(traced), ("n/a", "n/a", "11.4 % (smooth 10.2 %)",
                                                   seconds(300.0)))
        self.assertEqual(describe_reference({"path_tracing": {"paths_per_point": 8192}}),
                         "path tracing, 8,192 paths a point")

    def test_every_run_and_the_fronts(self):
        sweep = fixture("sweeps/actor-sweep.json")
        pooled = {m: max((f for f in sweep["fronts"] if f["mode"] == m),
                         key=lambda f: len(f["oracles"]))["runs"] for m in ("static", "spacetime")}
        trade = section(self.paper, 1)
        for i, r in enumerate(sweep["runs"]):
            s = r["settings"]
            self.assertRow(trade, "ACTOR", r["mode"], "eps %g, min area %g, %s" % (
                s["eps"], s["min_area"], s["oracle"]), seconds(r["timing"]["total_s"]),
                seconds(r["work"]["modelled_s"]),
                percent(r["error"]["max_rel_rms"]), percent(r["smooth_error"]["max_rel_rms"]),
                percent(r["flicker"]), jump(r), "{:,}".format(r["counts"]["elements"]),
                "yes" if i in pooled[r["mode"]] else "")

    def test_oracles_per_front_and_at_the_same_settings(self):
        sweep = fixture("sweeps/actor-sweep.json")
        oracles = section(self.paper, 2)
        self.assertTrue(oracles.startswith("\n## 2. Refinement oracles compared\n"))
        for oracle, entries in sweep["equal_error_speedup_by_oracle"].items():
            cells = ["%.2fx at %s" % (e["speedup"], percent(e["error"])) if "speedup" in e
                     else "at least %.1fx at %s" % (e["speedup_at_least"], percent(e["error"]))
                     for e in entries]
            self.assertRow(oracles, "actor", oracle, "; ".join(cells))
        default = sweep["runs"][sweep["default_runs"]["spacetime"]]["settings"]
        fronts = {f["oracles"][0]: f["runs"] for f in sweep["fronts"]
                  if f["mode"] == "spacetime" and len(f["oracles"]) == 1}
        same = [(i, r) for i, r in enumerate(sweep["runs"]) if r["mode"] == "spacetime"
                and (r["settings"]["eps"], r["settings"]["min_area"]) ==
                (default["eps"], default["min_area"])]
        self.assertEqual(len(same), len(fronts))
        for i, r in same:
            c = r["counts"]
            self.assertRow(oracles, "actor", r["settings"]["oracle"], "eps %g, min area %g" % (
                default["eps"], default["min_area"]), seconds(r["timing"]["total_s"]),
                percent(r["error"]["max_rel_rms"]), percent(r["flicker"]), jump(r),
                "{:,}".format(c["links"]), "{:,}".format(c["time_splits"]),
                "{:,}".format(c["pushdowns"]), megabytes(r["memory"]["hierarchy_bytes"]),
                "yes" if i in fronts[r["settings"]["oracle"]] else "")

    def test_bench_quotes_times_and_memory(self):
        results = section(self.paper, 3)
        self.assertIn("same settings", results.splitlines()[1])
        for scene in ("actor", "light"):
            bench = fixture(scene + "-bench.json")
            s, t, c = bench["static"], bench["spacetime"], bench["comparison"]
            total = s["timing"]["total_s"]
            self.assertRow(results, scene.upper(), "strad", "%s (%s x %d)" % (
                seconds(total), seconds(total / bench["frames"]), bench["frames"]),
                seconds(t["timing"]["total_s"]), "%.2fx" % c["speedup"],
                megabytes(s["memory"]["peak_rss_bytes"]), megabytes(t["memory"]["peak_rss_bytes"]),
                "%.2fx" % c["memory_ratio"], "%s mean, %s max" % (
                    percent(c["error"]["mean_rel_rms"]), percent(c["error"]["max_rel_rms"])))
            reflector = c.get("reflector_error")
            self.assertRow(results, scene.upper(), "%.2fx" % c["hierarchy_ratio"], "%s / %s" % (
                megabytes(s["memory"]["hierarchy_bytes"]), megabytes(t["memory"]["hierarchy_bytes"])),
                "%s mean, %s max" % (percent(reflector["mean_rel_rms"]),
                                     percent(reflector["max_rel_rms"])) if reflector else "n/a")
            self.assertIn("strad on %s (%d cores)" % (bench["run"]["machine"]["cpu_model"],
                                                      bench["run"]["machine"]["cores"]), results)

    def test_bench_counts_and_timing(self):
        results = section(self.paper, 3)
        for scene in ("actor", "light"):
            bench = fixture(scene + "-bench.json")
            for mode in ("static", "spacetime"):
                counts, t = bench[mode]["counts"], bench[mode]["timing"]
                self.assertRow(results, scene.upper(), mode, *("{:,}".format(counts[k]) for k in (
                    "elements", "links", "space_splits", "time_splits", "pushdowns", "iterations",
                    "rays", "form_factors")))
                self.assertRow(results, scene.upper(), mode, *(
                    "%.2f" % t[k] if k in t else "n/a" for k in (
                        "total_s", "refine_s", "visibility_s", "form_factor_s",
                        "refine_overhead_s", "gather_s", "push_pull_s")))

    def test_doubling_keeps_the_fastest_run(self):
        base = min((fixture(p) for p in ("doubling/actor-spacetime-1.json",
                                         "doubling/actor-spacetime-2.json")),
                   key=lambda r: r["timing"]["total_s"])
        doubled = fixture("doubling/actor-150-spacetime-1.json")
        doubling = section(self.paper, 4)
        a, b = base["timing"]["total_s"], doubled["timing"]["total_s"]
        self.assertRow(doubling, "time", seconds(a), seconds(b), "%+.0f %%" % (100 * (b / a - 1)))
        a, b = base["memory"]["hierarchy_bytes"], doubled["memory"]["hierarchy_bytes"]
        self.assertRow(doubling, "hierarchy bytes", megabytes(a), megabytes(b),
                       "%+.0f %%" % (100 * (b / a - 1)))
        a, b = base["counts"]["links"], doubled["counts"]["links"]
        self.assertRow(doubling, "links", "{:,}".format(a), "{:,}".format(b),
                       "%+.0f %%" % (100 * (b / a - 1)))

    def test_long_animations_whole_and_in_windows(self):
        doubling = section(self.paper, 4)
        per_frame = fixture("actor-bench.json")["static"]["timing"]["total_s"] / 75
        self.assertRow(doubling, "75", "4.00 s (1.00x)", "1.00x", "40.0 MB (1.00x)", "20.0 MB", "",
                       "", "", "", seconds(75 * per_frame))
        # The fixture's 3,000 frames model 28x the work of its 75 (140 s over 5 s).
        self.assertRow(doubling, "3000", "", "", "", "", "100.0 s (25.00x)", "28.00x",
                       "60.0 MB (1.50x)", "30.0 MB", seconds(3000 * per_frame))
        self.assertIn("in windows of at most 150 frames", doubling)

    def test_seams_beside_the_whole_solve_at_the_same_settings(self):
        doubling = section(self.paper, 4)
        self.assertRow(doubling, "ACTOR", "bf", "whole", "10.6 %", "3.4 %", "2.9 %", "1,100,000",
                       "46.0 MB", "25.0 s")
        self.assertRow(doubling, "ACTOR", "bf", "windows of 25", "10.4 %", "3.3 %", "3.1 %",
                       "1,800,000", "22.0 MB", "20.0 s")

    def test_indirect_time_and_a_scene_not_run(self):
        bench = fixture("actor-bench.json")
        direct = {m: bench[m]["timing"]["direct_s"]
                  for m in ("static", "spacetime")}
        indirect = {m: bench[m]["timing"]["total_s"] - direct[m] for m in direct}
        indirect_section = section(self.paper, 5)
        self.assertRow(indirect_section, "ACTOR", seconds(direct["static"]),
                       seconds(direct["spacetime"]),
                       "%.2fx" % (direct["static"] / direct["spacetime"]),
                       seconds(indirect["static"]), seconds(indirect["spacetime"]),
                       "%.2fx" % (indirect["static"] / indirect["spacetime"]))
        self.assertRow(indirect_section, "LIGHT", "not run")

    def test_table1_and_its_sensitivity(self):
        lifetimes = fixture("actor-lifetimes.json")
        t1 = lifetimes["table1"]
        table1 = section(self.paper, 6)
        self.assertRow(table1, "ACTOR", "69.1 %", percent(t1["direct_constant_fraction"]),
                       "49.5 %", percent(t1["indirect_constant_fraction"]),
                       "%.2f" % lifetimes["coherence_bound"],
                       "{:,}".format(lifetimes["totals"]["link_frames"]),
                       "{:,}".format(lifetimes["totals"]["runs"]))
        entries = lifetimes["sensitivity"]
        direct = [e["table1"]["direct_constant_fraction"] for e in entries]
        indirect = [e["table1"]["indirect_constant_fraction"] for e in entries]
        # The paper's direct share, 69.1 %, lies between the fixture's 2nd and 3rd thresholds
        # (linear in log threshold); its indirect 49.5 % is above all of the fixture's.
        (low, f0), (high, f1) = [(entries[k]["energy_threshold"], direct[k]) for k in (1, 2)]
        self.assertTrue(f0 < 0.691 < f1 and max(indirect) < 0.495)
        meets = low * (high / low) ** ((0.691 - f0) / (f1 - f0))
        self.assertRow(table1, "ACTOR", "direct", "69.1 %", *[percent(f) for f in direct],
                       "%.3g %%" % (100 * meets))
        self.assertRow(table1, "ACTOR", "indirect", "49.5 %", *[percent(f) for f in indirect],
                       "below at every threshold (closest %s)" % percent(max(indirect)))
        self.assertIn(row("scene", "links", "paper", *["%g %%" % (100 * e["energy_threshold"])
                                                       for e in entries]), table1)

    def test_figures(self):
        if importlib.util.find_spec("matplotlib") is None:
            self.assertIn("Not drawn: matplotlib is missing", section(self.paper, 7))
            # Recorded as a skip, not passed: the figures themselves went unchecked.
            self.skipTest("matplotlib is missing: only the note that says so is checked")
        drawn = 0
        for name in FIGURES:
            self.assertIn("](figures/%s)" % name, self.paper)
            self.assertTrue(os.path.getsize(os.path.join(self.work, "reports", "figures", name)))
            drawn += 1
        self.assertEqual(drawn, len(FIGURES))

    def test_frames_not_rendered(self):
        self.assertIn("\nNot rendered.\n", section(self.paper, 8))

    def test_lists_the_reports_and_the_wall_time(self):
        files = section(self.paper, 9)
        listed = 0
        for path in glob.glob(os.path.join(FIXTURES, "**", "*.json"), recursive=True):
            relative = os.path.relpath(path, FIXTURES)
            if relative.startswith("sweeps/actor/"):
                continue  # a sweep's runs are listed as their folder
            self.assertIn("- `%s`\n" % relative, files)
            listed += 1
        self.assertIn("- `sweeps/actor/ (1 solve reports, one a run)`\n", files)
        # The fixtures: a sweep, a reference, two benches, the lifetimes, three doubling runs, two
        # long animations and a windowed solve.
        self.assertEqual(listed, 11)
        self.assertIn("docs/spec-extensions.md", files)
        self.assertIn("took %d s up to it" % WALL_TIME, files)

    def test_links_the_movies_that_exist_next_to_flicker_and_frames(self):
        work = tempfile.mkdtemp(prefix="paper_report_test.movies.")
        try:
            shutil.copytree(self.reports, os.path.join(work, "reports"))
            os.makedirs(os.path.join(work, "reports", "movies"))
            open(os.path.join(work, "reports", "movies", "actor-side-by-side.png"), "w").close()
            run(work, "--reports", "reports")
            with open(os.path.join(work, "reports", "paper.md")) as f:
                paper = f.read()
        finally:
            shutil.rmtree(work)
        link = "[ACTOR](movies/actor-side-by-side.png)"
        self.assertIn(link, section(paper, 1))
        self.assertIn(link, section(paper, 8))
        self.assertNotIn("[LIGHT](movies/", paper)  # none for LIGHT
        self.assertNotIn("movies/", self.paper)     # none without movies

    def test_memory_by_kind_for_both_modes(self):
        work = tempfile.mkdtemp(prefix="paper_report_test.kinds.")
        try:
            shutil.copytree(self.reports, os.path.join(work, "reports"))
            for scene in ("actor", "light"):
                path = os.path.join(work, "reports", "%s-bench.json" % scene)
                with open(path) as f:
                    bench = json.load(f)
                for i, mode in enumerate(("static", "spacetime")):
                    bench[mode]["memory"]["hierarchy_bytes_by_kind"] = {
                        "elements": (i + 1) * MB, "links": 3 * MB, "element_slopes": 0}
                with open(path, "w") as f:
                    json.dump(bench, f)
            run(work, "--reports", "reports")
            with open(os.path.join(work, "reports", "paper.md")) as f:
                results = section(f.read(), 3)
        finally:
            shutil.rmtree(work)
        self.assertIn(row("kind", "ACTOR f-b-f", "ACTOR s-t", "LIGHT f-b-f", "LIGHT s-t"), results)
        self.assertIn(row("elements", "1.0 MB", "2.0 MB", "1.0 MB", "2.0 MB"), results)
        self.assertIn(row("links", "3.0 MB", "3.0 MB", "3.0 MB", "3.0 MB"), results)
        self.assertNotIn("| element slopes |", results)  # zero everywhere
        self.assertIn("| frame sample memo |", results)
        self.assertIn("| visibility structures |", results)
        self.assertNotIn("hierarchy_bytes_by_kind", section(self.paper, 3))  # none in fixtures

    def test_says_how_the_runs_were_timed(self):
        self.assertIn("each solve timed once", section(self.paper, 1))

    def test_names_the_profile_and_the_time_at_the_top(self):
        top = self.paper.split("\n## ")[0]
        self.assertIn("with its `default` profile of sweeps", top)
        self.assertIn("`--config profile=full`", top)
        self.assertIn(", in %d s, build included" % WALL_TIME, top)

    def test_cites_no_issue_numbers(self):
        self.assertNotIn("issue", self.paper.lower())


class MissingReports(Rendered):
    """An empty reports folder: every section says what is missing."""

    @classmethod
    def setUpClass(cls):
        cls.reports = tempfile.mkdtemp(prefix="paper_report_test.empty.")
        super().setUpClass()

    @classmethod
    def tearDownClass(cls):
        super().tearDownClass()
        shutil.rmtree(cls.reports)

    def test_each_section_says_what_is_missing(self):
        for number, words in ((1, "No sweep report found"),
                              (2, "No sweep with several space-time oracles found."),
                              (3, "No bench report found."),
                              (4, "Not run (needs reports/doubling/actor-spacetime-1.json and "
                                  "reports/doubling/actor-150-spacetime-1.json)."),
                              (4, "Not run (needs reports/lengths/actor-75-whole.json)."),
                              (4, "Not run (needs reports/windows)."),
                              (6, "No lifetimes report found."),
                              (8, "Not rendered.")):
            self.assertIn(words, section(self.paper, number))

    def test_draws_no_figure(self):
        self.assertFalse(os.path.exists(os.path.join(self.work, "reports", "figures")))


class CommandLine(unittest.TestCase):
    def test_summary_quotes_the_reports_and_skips_missing_ones(self):
        paths = [os.path.join(FIXTURES, p) for p in (
            "sweeps/actor-sweep.json", "actor-bench.json", "actor-lifetimes.json", "missing.json")]
        text = run(FIXTURES, "--summary", *paths)
        for entry in fixture("sweeps/actor-sweep.json")["equal_error_speedup"]:
            if "speedup" in entry:
                self.assertIn("%.2fx (%.1f s / %.1f s)" % (
                    entry["speedup"], entry["static_s"], entry["spacetime_s"]), text)
            else:
                self.assertIn("not reached by " + " and ".join(entry["unreached"]), text)
        c = fixture("actor-bench.json")["comparison"]
        self.assertIn("%7.2fx %7.2fx %9.2fx" % (c["speedup"], c["memory_ratio"],
                                                c["hierarchy_ratio"]), text)
        t1 = fixture("actor-lifetimes.json")["table1"]
        self.assertIn("direct %5.1f %%  indirect %5.1f %%" % (
            100 * t1["direct_constant_fraction"], 100 * t1["indirect_constant_fraction"]), text)

    def test_pick_frames_includes_the_worst_frame(self):
        for scene in ("actor", "light"):
            errors = fixture(scene + "-bench.json")["comparison"]["error"]["per_frame"]
            worst = max(range(len(errors)), key=lambda k: errors[k])
            frames = [int(k) for k in run(FIXTURES, "--pick-frames", os.path.join(
                FIXTURES, scene + "-bench.json")).strip().split(",")]
            self.assertIn(worst, frames)
            self.assertEqual(frames, sorted(set(frames)))
            self.assertTrue(all(0 <= k < len(errors) for k in frames))


if __name__ == "__main__":
    unittest.main()

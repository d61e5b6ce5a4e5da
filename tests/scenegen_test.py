"""scripts/scenegen against ground truth, and scenes/ against what scripts/make_scenes.py writes.

The closed-form form factors of scenegen/analytic.py against tabulated values, exact identities
(a box's floor sends everything to its five other faces; reciprocity) and Hottel's crossed
strings for long strips, with the loss through the strips' ends bounded; the Monte Carlo
estimate of blocked_reference, with the blocker out of the way, against the closed form within
four standard errors of the estimator, its variance integrated here; the blocked squares'
quadrature against the closed form with nothing in the way, converged, and against a Monte Carlo
of its own; the descriptions' blocked and hinged values what those quadratures give for the
geometry the files hold; and every scene under scenes/ byte for byte as make_scenes.py writes
it, with none missing or extra.
Run from tests/: /usr/bin/python3 -m unittest -v scenegen_test
"""

import json
import math
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
SCRIPTS = os.path.join(REPO, "scripts")
SCENES = os.path.join(REPO, "scenes")
sys.path.insert(0, SCRIPTS)

from scenegen.analytic import (BLOCKED_UNCERTAINTY, BLOCKER_CENTRE,  # noqa: E402
                               blocked_reference, blocker_box, ff_hinged_squares,
                               ff_parallel_rectangles, ff_perpendicular_rectangles,
                               ff_unit_squares_blocked, ff_unit_squares_blocked_monte_carlo,
                               make_blocker_crossing)
from scenegen.motion import forth_and_back, pose_at, walking_motion  # noqa: E402
from scenegen.paper_scenes import ACTOR1_PATH, make_long_actor  # noqa: E402
from scenegen.scene import world_aabb  # noqa: E402
from scenegen.validation import validate  # noqa: E402


def gauss_legendre(n):
    """The n-point Gauss-Legendre rule on [0, 1] (Newton on P_n from Chebyshev-like guesses)."""
    rule = []
    for i in range(1, n + 1):
        x = math.cos(math.pi * (i - 0.25) / (n + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for k in range(2, n + 1):
                p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
            dp = n * (x * p1 - p0) / (x * x - 1)
            step = p1 / dp
            x -= step
            if abs(step) < 1e-16:
                break
        rule.append(((x + 1) / 2, 1 / ((1 - x * x) * dp * dp)))
    return rule


def over_unit_square_pairs(kernel, n=24):
    """The mean of kernel(r^2) over pairs of points of two parallel unit squares 1 apart,
    directly opposed: over the differences (a, b) of their coordinates, whose density on
    [-1, 1]^2 is (1 - |a|)(1 - |b|), folded onto [0, 1]^2. The integrand is analytic there (its
    nearest singularity, at a^2 + b^2 = -1, is 1 off the square): 24 points converge to rounding.
    """
    rule = gauss_legendre(n)
    return 4 * sum(wa * wb * (1 - a) * (1 - b) * kernel(1 + a * a + b * b)
                   for a, wa in rule for b, wb in rule)


class ClosedForms(unittest.TestCase):
    def test_catalogue_values(self):
        # Published values, each to 4 decimals, so within half the last one. Directly opposed
        # unit squares 1 apart, 0.1998, and unit squares at 90 degrees sharing an edge, 0.2000
        # (Howell, "A Catalog of Radiation Heat Transfer Configuration Factors", 3rd edition: the
        # factor for identical, parallel, directly opposed rectangles, and C-14). Opposed 1 x 1.5
        # rectangles 0.5 apart, 0.4756, and 1 x 0.5 rectangles at 90 degrees on their common
        # 0.5 edge, 0.1493 (Siegel and Howell, "Thermal Radiation Heat Transfer", 4th edition,
        # pp. 843-844, as the EES view factor library's examples f3d_1 and f3d_2 work them).
        values = (
            (ff_parallel_rectangles(1, 1, 1), 0.1998),
            (ff_perpendicular_rectangles(1, 1, 1), 0.2000),
            (ff_parallel_rectangles(1, 1.5, 0.5), 0.4756),
            (ff_perpendicular_rectangles(1, 1, 0.5), 0.1493),
        )
        checked = 0
        for computed, published in values:
            with self.subTest(published=published):
                self.assertLessEqual(abs(computed - published), 5e-5)
            checked += 1
        self.assertEqual(checked, 4)

    def test_a_box_floor_sees_its_five_other_faces_with_form_factors_summing_to_1(self):
        # Every direction above the floor meets a wall or the ceiling. The floor is a x b (x, y)
        # and the box c high: the walls on its edges of length a are c high and b away across it.
        boxes = ((1, 1, 1), (1, 2, 0.5), (3, 1, 2), (0.2, 5, 1), (4, 4, 0.1))
        checked = 0
        for a, b, c in boxes:
            with self.subTest(box=(a, b, c)):
                total = (ff_parallel_rectangles(a, b, c) +
                         2 * ff_perpendicular_rectangles(c, b, a) +
                         2 * ff_perpendicular_rectangles(c, a, b))
                # Rounding of sums of terms of order 1 and their logarithms.
                self.assertLessEqual(abs(total - 1), 1e-12)
            checked += 1
        self.assertEqual(checked, 5)

    def test_reciprocity_of_perpendicular_rectangles(self):
        # A1 F12 = A2 F21: a w x l rectangle to an h x l one, and back.
        pairs = ((1, 1, 1), (0.2, 3, 1), (3, 0.2, 1), (1, 2, 0.5), (5, 0.1, 2))
        checked = 0
        for h, w, l in pairs:
            with self.subTest(h=h, w=w, l=l):
                self.assertAlmostEqual(w * ff_perpendicular_rectangles(h, w, l),
                                       h * ff_perpendicular_rectangles(w, h, l), delta=1e-13)
            checked += 1
        self.assertEqual(checked, 5)

    def test_long_strips_tend_to_hottels_crossed_strings(self):
        # Infinitely long strips (Hottel's crossed strings): directly opposed of width a at
        # distance c, sqrt(1 + (c / a)^2) - c / a; at 90 degrees sharing an edge, from width w to
        # height h, (w + h - sqrt(w^2 + h^2)) / (2 w). Of length L they lose what a receiving
        # point would see past the ends, no more than beyond the half-planes there: with d the
        # point's distance to an end, (1 - d / sqrt(d^2 + c^2)) / 2 opposed, averaging to
        # (L - sqrt(L^2 + c^2) + c) / L; at 90 degrees, y from the shared edge, under
        # atan(y / d) / (2 pi) (the sender taken infinitely high), averaging over the receiver to
        # (w L atan(w / L) + w^2 / 4 ln(1 + L^2 / w^2) - L^2 / 4 ln(1 + w^2 / L^2)) / (pi L w).
        length, checked = 1000.0, 0
        for a, c in ((1.0, 1.0), (2.0, 0.5), (0.5, 2.0)):
            with self.subTest(opposed=(a, c)):
                infinite = math.sqrt(1 + (c / a) ** 2) - c / a
                lost = infinite - ff_parallel_rectangles(a, length, c)
                self.assertGreaterEqual(lost, 0)
                self.assertLessEqual(lost, (length - math.hypot(length, c) + c) / length)
            checked += 1
        for w, h in ((1.0, 1.0), (1.0, 3.0), (2.0, 0.5)):
            with self.subTest(perpendicular=(w, h)):
                infinite = (w + h - math.hypot(w, h)) / (2 * w)
                lost = infinite - ff_perpendicular_rectangles(h, w, length)
                bound = (w * length * math.atan(w / length) +
                         w * w / 4 * math.log(1 + (length / w) ** 2) -
                         length ** 2 / 4 * math.log1p((w / length) ** 2)) / (math.pi * length * w)
                self.assertGreaterEqual(lost, 0)
                self.assertLessEqual(lost, bound)
            checked += 1
        self.assertEqual(checked, 6)

    def test_the_pair_integral_reproduces_the_closed_form(self):
        # The quadrature the Monte Carlo test below takes its variance from, on the mean itself.
        mean = over_unit_square_pairs(lambda r2: 1 / (math.pi * r2 * r2))
        self.assertAlmostEqual(mean, ff_parallel_rectangles(1, 1, 1), delta=1e-13)


class MonteCarlo(unittest.TestCase):
    def test_the_unblocked_estimate_is_within_four_standard_errors_of_the_closed_form(self):
        # blocked_reference samples pairs, the emitter's point stratified on a 447 x 447 grid and
        # the receiver's uniform, and averages cos cos / (pi r^2) = 1 / (pi r^4) over unblocked
        # ones. At t = 0 the blocker is far to the side, so it estimates the closed form. One
        # sample a stratum of equal probability has no more variance than plain sampling (the
        # strata's mean within-variance is at most the whole variance), so sd / sqrt(N) bounds
        # its standard error, sd^2 = E[g^2] - F^2 integrated over the pairs.
        scene = make_blocker_crossing()
        blocker = next(o for o in scene.objects if o["name"] == "blocker")
        low, high = world_aabb(blocker, 0.0)
        self.assertLess(high[0], 0.0)  # wholly to the side of both squares
        exact = ff_parallel_rectangles(1, 1, 1)
        second_moment = over_unit_square_pairs(lambda r2: 1 / (math.pi * r2 * r2) ** 2)
        samples = int(math.sqrt(200000)) ** 2
        standard_error = math.sqrt(second_moment - exact * exact) / math.sqrt(samples)
        estimate = blocked_reference(0.0, scene)
        self.assertLessEqual(abs(estimate - exact), 4 * standard_error)
        # blocker-blink's "+-0.001" for its blocked frame is at least two standard errors:
        # blocking only lowers the second moment.
        self.assertLessEqual(2 * math.sqrt(second_moment / samples), 0.001)


def description_of(name):
    with open(os.path.join(SCENES, "analytic", name + ".json")) as f:
        return json.load(f)


def stated(description, label):
    """The number after `label` ("F_b = ") in a scene's description."""
    match = re.search(re.escape(label) + r"([0-9.]+[0-9])", description)
    return float(match.group(1))


class BlockedSquares(unittest.TestCase):
    def setUp(self):
        self.lo, self.hi = blocker_box(BLOCKER_CENTRE)
        self.value = ff_unit_squares_blocked(self.lo, self.hi)

    def test_with_nothing_in_the_way_the_rule_is_the_closed_form(self):
        # A box beside the squares hides nothing from any receiver point.
        free = ff_unit_squares_blocked((2, 0.4, 2), (3, 0.6, 3), 4)
        self.assertAlmostEqual(free, ff_parallel_rectangles(1, 1, 1), delta=1e-9)

    def test_the_rule_is_converged(self):
        # Twice the cells between the same breaks: the uncertainty the description states.
        finer = ff_unit_squares_blocked(self.lo, self.hi, 4)
        self.assertLess(abs(self.value - finer), BLOCKED_UNCERTAINTY)
        self.assertLess(self.value, ff_parallel_rectangles(1, 1, 1))

    def test_a_monte_carlo_of_its_own_agrees_within_four_standard_errors(self):
        # Uniform point pairs and a segment test through the box's slabs: nothing in common with
        # the rule's projected shadow but the geometry.
        estimate, standard_error = ff_unit_squares_blocked_monte_carlo(self.lo, self.hi)
        self.assertLessEqual(abs(estimate - self.value), 4 * standard_error)
        self.assertLess(standard_error, 0.0004)

    def test_blocker_crossing_states_it_for_the_blocker_where_the_file_puts_it(self):
        scene = description_of("blocker-crossing")
        blocker = next(o for o in scene["objects"] if o["name"] == "blocker")
        for frame in range(10, 15):
            t = frame * scene["animation"]["duration"] / scene["animation"]["frames"]
            low, high = world_aabb(blocker, t)
            for a, b in zip(low + high, self.lo + self.hi):
                self.assertAlmostEqual(a, b, delta=1e-12)
        self.assertEqual(stated(scene["description"], "F_b = "), round(self.value, 7))


class HingedSquares(unittest.TestCase):
    def test_the_descriptions_state_f_for_the_far_edge_the_files_hold(self):
        for name in ("hinged-squares-1", "hinged-squares-0.01"):
            scene = description_of(name)
            receiver = next(o for o in scene["objects"] if o["name"] == "receiver_square")
            vertices = receiver["shape"]["vertices"]
            # The receiver leans from the shared edge x = z = 0 to its far edge (c, y, z).
            self.assertEqual(vertices[:2], [[0, 0, 0], [0, 1, 0]])
            c, _, z = vertices[2]
            self.assertEqual(vertices[3], [c, 0, z])
            f = ff_hinged_squares(0.0, far_edge=(c, z))
            self.assertEqual(stated(scene["description"], "Exact form factor F = "),
                             round(f, 7), name)


class ForthAndBack(unittest.TestCase):
    def test_every_second_pass_plays_the_motion_backward(self):
        motion = walking_motion(ACTOR1_PATH, 0.0, 3.0)
        long = forth_and_back(motion, 4)
        times = [k["time"] for k in long["keyframes"]]
        self.assertTrue(all(a < b for a, b in zip(times, times[1:])))
        self.assertAlmostEqual(times[-1], 12.0)
        for t in (0.0, 0.4, 1.3, 2.9, 3.0):
            forward = pose_at(motion, t)
            for at in (t, 6.0 - t, 6.0 + t, 12.0 - t):
                q, x = pose_at(long, at)
                for a, b in zip(q + x, forward[0] + forward[1]):
                    self.assertAlmostEqual(a, b, places=6)

    def test_a_long_actor_is_a_valid_scene_of_its_length(self):
        scene = make_long_actor(300)
        validate(scene)
        self.assertEqual(scene.animation["frames"], 300)
        self.assertAlmostEqual(scene.animation["duration"], 12.0)
        with self.assertRaises(ValueError):
            make_long_actor(100)


class CommittedScenes(unittest.TestCase):
    def test_every_scene_is_what_make_scenes_writes(self):
        committed = set()
        for folder, _, names in os.walk(SCENES):
            committed.update(os.path.relpath(os.path.join(folder, n), SCENES)
                             for n in names if n.endswith(".json"))
        with tempfile.TemporaryDirectory() as out:
            done = subprocess.run([sys.executable, os.path.join(SCRIPTS, "make_scenes.py"), out],
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            written = set()
            for folder, _, names in os.walk(out):
                written.update(os.path.relpath(os.path.join(folder, n), out) for n in names)
            self.assertEqual(sorted(committed - written), [], "committed but not generated")
            self.assertEqual(sorted(written - committed), [], "generated but not committed")
            compared = 0
            for name in sorted(written):
                with open(os.path.join(SCENES, name), "rb") as a, \
                        open(os.path.join(out, name), "rb") as b:
                    self.assertEqual(a.read(), b.read(), name)
                compared += 1
            # One line a scene written: every one was compared, and there were some.
            self.assertEqual(compared, len(done.stdout.splitlines()))
            self.assertGreater(compared, 0)


if __name__ == "__main__":
    unittest.main()

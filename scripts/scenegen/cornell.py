"""The Cornell box, from graphics.cornell.edu/online/box/data.html (millimetres -> metres)."""

import math

from .motion import keyframe
from .scene import Scene
from .validation import check
from .vectors import add, mul

CORNELL_MM = {
    "floor": [(552.8, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 559.2), (549.6, 0.0, 559.2)],
    "light": [(343.0, 548.8, 227.0), (343.0, 548.8, 332.0), (213.0, 548.8, 332.0),
              (213.0, 548.8, 227.0)],
    "ceiling": [(556.0, 548.8, 0.0), (556.0, 548.8, 559.2), (0.0, 548.8, 559.2),
                (0.0, 548.8, 0.0)],
    "back_wall": [(549.6, 0.0, 559.2), (0.0, 0.0, 559.2), (0.0, 548.8, 559.2),
                  (556.0, 548.8, 559.2)],
    "right_wall": [(0.0, 0.0, 559.2), (0.0, 0.0, 0.0), (0.0, 548.8, 0.0), (0.0, 548.8, 559.2)],
    "left_wall": [(552.8, 0.0, 0.0), (549.6, 0.0, 559.2), (556.0, 548.8, 559.2),
                  (556.0, 548.8, 0.0)],
    "short_block": [
        [(130.0, 165.0, 65.0), (82.0, 165.0, 225.0), (240.0, 165.0, 272.0), (290.0, 165.0, 114.0)],
        [(290.0, 0.0, 114.0), (290.0, 165.0, 114.0), (240.0, 165.0, 272.0), (240.0, 0.0, 272.0)],
        [(130.0, 0.0, 65.0), (130.0, 165.0, 65.0), (290.0, 165.0, 114.0), (290.0, 0.0, 114.0)],
        [(82.0, 0.0, 225.0), (82.0, 165.0, 225.0), (130.0, 165.0, 65.0), (130.0, 0.0, 65.0)],
        [(240.0, 0.0, 272.0), (240.0, 165.0, 272.0), (82.0, 165.0, 225.0), (82.0, 0.0, 225.0)]],
    "tall_block": [
        [(423.0, 330.0, 247.0), (265.0, 330.0, 296.0), (314.0, 330.0, 456.0),
         (472.0, 330.0, 406.0)],
        [(423.0, 0.0, 247.0), (423.0, 330.0, 247.0), (472.0, 330.0, 406.0), (472.0, 0.0, 406.0)],
        [(472.0, 0.0, 406.0), (472.0, 330.0, 406.0), (314.0, 330.0, 456.0), (314.0, 0.0, 456.0)],
        [(314.0, 0.0, 456.0), (314.0, 330.0, 456.0), (265.0, 330.0, 296.0), (265.0, 0.0, 296.0)],
        [(265.0, 0.0, 296.0), (265.0, 330.0, 296.0), (423.0, 330.0, 247.0), (423.0, 0.0, 247.0)]],
}
BLOCK_FACE_NAMES = ["top", "side1", "side2", "side3", "side4"]


def mm(points):
    return [tuple(round(c / 1000.0, 6) for c in p) for p in points]


def make_cornell():
    # The light shares the ceiling's plane: the ceiling is cut into four quads around the
    # light's rectangle (as the physical box has a hole there), so no two faces overlap.
    emission = (18.4, 15.6, 8.0)
    d = ("The Cornell box from its official measured data (graphics.cornell.edu/online/box/"
         "data.html), millimetres converted to metres; the data's vertex order is kept (every "
         "wall faces into the box, every block face outward, the light down, as the generator "
         "checks). The red left wall (x ~ 0.55 m) is slightly bent in the data and is split by "
         "the loader. The ceiling is cut into four quads around the light's rectangle (the "
         "physical box has a hole for the light there) so that the light and the ceiling, which "
         "share a plane, do not overlap. The blocks have no bottom faces (as in the data). "
         "Reflectances: white (0.75, 0.75, 0.75), red (0.63, 0.06, 0.04), green (0.15, 0.48, "
         "0.09); the light is black with emission (18.4, 15.6, 8.0) W/m^2 (a warm white, "
         "0.13 x 0.105 m = 0.01365 m^2, so 0.213 W in the green channel). Camera as in the "
         "data: at (0.278, 0.273, -0.8) looking +z, 35 mm lens on a 25 mm film (39.3 "
         "degrees). Static.")
    s = Scene("cornell", d)
    s.material("white", (0.75, 0.75, 0.75))
    s.material("red", (0.63, 0.06, 0.04))
    s.material("green", (0.15, 0.48, 0.09))
    s.material("light", (0.0, 0.0, 0.0), emission)
    s.quad("floor", "white", mm(CORNELL_MM["floor"]))
    s.quad("light", "light", mm(CORNELL_MM["light"]), emit_normal=(0, -1, 0))
    # Ceiling around the hole: x in [0, 0.556], z in [0, 0.5592], hole x [0.213, 0.343],
    # z [0.227, 0.332]; fronts face down (-y) like the data's ceiling.
    y = 0.5488
    s.rect("ceiling_front", "white", "y", y, (0.0, 0.227), (0.0, 0.556), -1)
    s.rect("ceiling_back", "white", "y", y, (0.332, 0.5592), (0.0, 0.556), -1)
    s.rect("ceiling_right", "white", "y", y, (0.227, 0.332), (0.0, 0.213), -1)
    s.rect("ceiling_left", "white", "y", y, (0.227, 0.332), (0.343, 0.556), -1)
    check(abs(sum(p[0] for p in CORNELL_MM["ceiling"]) / 4 - 278.0) < 1e-9 and
          all(p[1] == 548.8 for p in CORNELL_MM["ceiling"]), "cornell: ceiling data changed")
    s.quad("back_wall", "white", mm(CORNELL_MM["back_wall"]))
    s.quad("right_wall_green", "green", mm(CORNELL_MM["right_wall"]))
    s.quad("left_wall_red", "red", mm(CORNELL_MM["left_wall"]), allow_bent=True)
    for block in ("short_block", "tall_block"):
        for face_name, verts in zip(BLOCK_FACE_NAMES, CORNELL_MM[block]):
            s.quad("%s_%s" % (block, face_name), "white", mm(verts))
    centre = (0.278, 0.2744, 0.2796)
    s.interior_checks = [("floor", centre, "toward"), ("ceiling", centre, "toward"),
                         ("back_wall", centre, "toward"), ("right_wall", centre, "toward"),
                         ("left_wall", centre, "toward"), ("light", centre, "toward")]
    for block in ("short_block", "tall_block"):
        pts = [p for f in CORNELL_MM[block] for p in mm(f)]
        lo = tuple(min(p[i] for p in pts) for i in range(3))
        hi = tuple(max(p[i] for p in pts) for i in range(3))
        s.interior_checks.append((block, mul(add(lo, hi), 0.5), "away"))
    s.room = ((-0.001, -0.001, -0.001), (0.557, 0.55, 0.56))
    fov = math.degrees(2.0 * math.atan(0.0125 / 0.035))
    s.set_camera((0.278, 0.273, -0.8), (0.278, 0.273, 0.0), round(fov, 3))
    return s


def make_cornell_moving():
    """The Cornell box with a small cube that flies across it under the light: a moving
    shadow over the floor and the blocks, and a moving occluder of the light itself."""
    s = make_cornell()
    s.name = "cornell-moving"
    s.animation = {"duration": 2.0, "frames": 30}
    s.description = (
        "The Cornell box of cornell.json with a white 0.08 m cube that flies from the left wall "
        "to the right one over 2 s (30 frames, frame k at t = k/15 s), 0.1 m under the ceiling "
        "and turning about the vertical: it passes under the light at t = 1 s, so its shadow "
        "sweeps the floor and the blocks and the light is partly hidden for a few frames. For "
        "comparing oracles on a moving shadow in a closed room; no exact answer.")
    y, z = 0.40, 0.28
    motion = {"keyframes": [keyframe(0.0, (0.08, y, z), 0.0),
                            keyframe(2.0, (0.48, y, z), 90.0)]}
    s.box("flying_cube", "white", (-0.04, -0.04, -0.04), (0.04, 0.04, 0.04), motion=motion)
    return s

#!/usr/bin/python3
"""Writes strad's built-in scenes (scenes/*.json, scenes/analytic/*.json) as "strad-scene/1".

Run from anywhere: /usr/bin/python3 scripts/make_scenes.py [FOLDER]
Given a FOLDER, the scenes go there in the same layout instead of into scenes/ (so that
tests/scenegen_test.py can compare them with the committed ones).
/usr/bin/python3 scripts/make_scenes.py --long-actor FRAMES FILE writes ACTOR played forth and
back to FRAMES frames (a multiple of 75), for the measurements of long animations.
Standard library only; the scenes are built by the scenegen package next to this script. Every
scene is checked before it is written (scenegen/validation.py): faces are non-degenerate, planar
and convex (except the measured, slightly bent Cornell walls, which the loader splits),
reflectance lies in [0, 1), emitters face the room, static boxes do not interpenetrate, no two
same-facing faces overlap in one plane (z-fighting), and moving objects stay clear of the
furniture, of each other and inside the room at every sampled time.
"""

import os
import sys

from scenegen.analytic import (check_form_factor_formulas, make_blocker_blink,
                               make_blocker_crossing, make_blocker_passing, make_furnace,
                               make_furnace_moving_block, make_hinged_squares,
                               make_parallel_squares, make_perpendicular_squares,
                               make_static_room)
from scenegen.cornell import make_cornell, make_cornell_moving
from scenegen.paper_scenes import make_actor, make_light, make_long_actor
from scenegen.validation import SceneError, validate
from scenegen.writer import write_scene

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES_DIR = os.path.join(REPO, "scenes")


def write_checked(scene, path, shown):
    try:
        faces, bent = validate(scene)
    except SceneError as e:
        print("error: " + str(e), file=sys.stderr)
        return 1
    write_scene(scene, path)
    moving = sum(1 for o in scene.objects if "motion" in o)
    note = " (%d bent quad split by the loader)" % bent if bent else ""
    print("%-44s %4d faces%s, %d objects (%d moving)" % (
        shown, faces, note, len(scene.objects), moving))
    return 0


def main(argv):
    if len(argv) == 4 and argv[1] == "--long-actor":
        try:
            scene = make_long_actor(int(argv[2]))
        except ValueError as e:
            print("error: " + str(e), file=sys.stderr)
            return 2
        return write_checked(scene, argv[3], argv[3])
    if len(argv) > 2:
        print("usage: make_scenes.py [FOLDER] | --long-actor FRAMES FILE", file=sys.stderr)
        return 2
    out_dir = argv[1] if len(argv) == 2 else SCENES_DIR
    check_form_factor_formulas()
    scenes = [
        (make_actor(3.0, 75, 1.0, "actor"), "actor.json"),
        (make_light(), "light.json"),
        (make_actor(6.0, 150, 2.0, "actor-150"), "actor-150.json"),
        (make_cornell(), "cornell.json"),
        (make_cornell_moving(), "cornell-moving.json"),
        (make_parallel_squares(1.0), "analytic/parallel-squares.json"),
        (make_parallel_squares(2.0), "analytic/parallel-squares-2x2.json"),
        (make_perpendicular_squares(), "analytic/perpendicular-squares.json"),
        (make_hinged_squares(1.0), "analytic/hinged-squares-1.json"),
        (make_hinged_squares(0.01), "analytic/hinged-squares-0.01.json"),
        (make_furnace(0.5), "analytic/furnace-0.5.json"),
        (make_furnace(0.9), "analytic/furnace-0.9.json"),
        (make_furnace(0.99), "analytic/furnace-0.99.json"),
        (make_furnace(0.999), "analytic/furnace-0.999.json"),
        # The largest radiosity a scene may reach (kMaxRadiosity, solver/scene/scene.h): 1e30.
        (make_furnace(0.5, 5e29, "furnace-largest"), "analytic/furnace-largest.json"),
        (make_furnace_moving_block(), "analytic/furnace-moving-block.json"),
        (make_blocker_crossing(), "analytic/blocker-crossing.json"),
        (make_blocker_passing(), "analytic/blocker-passing.json"),
        (make_blocker_blink(), "analytic/blocker-blink.json"),
        (make_static_room(), "analytic/static-room.json"),
    ]
    for scene, relpath in scenes:
        shown = "scenes/" + relpath if len(argv) < 2 else os.path.join(out_dir, relpath)
        if write_checked(scene, os.path.join(out_dir, relpath), shown):
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

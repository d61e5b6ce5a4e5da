"""The paper's scenes: ACTOR (and ACTOR-150, its doubling experiment) and LIGHT."""

from .motion import forth_and_back, keyframe, scale_motion_time, walking_motion
from .room import LAMP_X, add_ceiling_lamp, add_furniture, add_room_shell, room_materials
from .scene import Scene


def add_actor(s, prefix, cloth, motion):
    """A person-sized box (0.5 x 1.55 x 0.3 m, front toward local +z) with a head on top,
    both driven by the same keyframes."""
    s.box(prefix + "_body", cloth, (-0.25, 0.0, -0.15), (0.25, 1.55, 0.15), motion=motion,
          group=prefix)
    s.box(prefix + "_head", "actor_skin", (-0.10, 1.55, -0.11), (0.10, 1.80, 0.11),
          motion=motion, group=prefix)


ACTOR1_PATH = [(1.30, 4.30), (1.75, 3.00), (2.55, 2.25), (3.55, 2.00)]
ACTOR2_PATH = [(4.55, 0.95), (4.05, 1.90), (3.15, 3.30), (2.35, 4.10)]


def room_camera(s):
    s.set_camera((3.0, 1.9, 4.85), (3.0, 1.0, 1.0), 75)


def make_actor(duration, frames, time_scale, name, passes=1):
    d = ("The paper's ACTOR scene (Damez & Sillion 1999, section 3.1, Fig. 1 left): a furnished "
         "6 x 3 x 5 m room (y up, floor at y = 0; camera near the front wall z = 5 looking at "
         "the back wall z = 0, so +x is on the right) with a desk under a window, a desk chair, "
         "a bookcase with books, a reading chair, a cupboard, a sofa, a coffee table on a rug "
         "and two ceiling lamps (emitting panels 0.4 x 1.3 m, 20 W/m^2, facing down, 5 mm "
         "below their housings). Two person-sized actors (0.5 x 1.55 x 0.3 m body plus a head, "
         "1.8 m tall) walk along different paths, turning about y as they go: actor1 from the "
         "front left toward the desk and then to the right, actor2 from the cupboard across "
         "the room to the front left. %g s, %d frames." % (duration, frames))
    if time_scale != 1.0:
        d += (" This is the paper's doubling experiment ('doubling the duration of the time "
              "interval with equivalent movement'): the same paths and turns as actor.json, "
              "every keyframe time scaled by %g, so the actors move at 1/%g of the speed and "
              "each frame sees the same small displacement divided by %g; the frame rate "
              "(25 frames per second) is unchanged." % (time_scale, time_scale, time_scale))
    if passes > 1:
        d += (" Played forth and back, %d passes of 75 frames: the actors walk their paths "
              "backward on every second pass." % passes)
    s = Scene(name, d, duration, frames)
    room_materials(s)
    s.material("actor1_cloth", (0.60, 0.30, 0.20))
    s.material("actor2_cloth", (0.20, 0.42, 0.25))
    s.material("actor_skin", (0.70, 0.55, 0.45))
    add_room_shell(s)
    add_furniture(s)
    for side in ("left", "right"):
        add_ceiling_lamp(s, side)
    for actor, path in (("actor1", ACTOR1_PATH), ("actor2", ACTOR2_PATH)):
        motion = scale_motion_time(walking_motion(path, 0.0, 3.0), time_scale)
        add_actor(s, actor, actor + "_cloth", forth_and_back(motion, passes))
    room_camera(s)
    return s


def make_long_actor(frames):
    """ACTOR played forth and back to `frames` frames (a multiple of 75), at 25 frames a second:
    the memory and time of long animations."""
    if frames % 75 != 0 or frames <= 0:
        raise ValueError("a long ACTOR has a multiple of 75 frames, not %d" % frames)
    return make_actor(frames / 25.0, frames, 1.0, "actor-%d" % frames, frames // 75)


def make_light():
    d = ("The paper's LIGHT scene (Damez & Sillion 1999, section 3.1, Fig. 1 right): the ACTOR "
         "room without actors (and without the reading chair), two ceiling lamps (0.4 x 1.3 m, "
         "20 W/m^2, facing down) and a lower wall lamp on the left wall (0.6 x 0.4 m at "
         "0.8-1.2 m height, 30 W/m^2, facing +x into the room). A 1 x 1 m panel, 3 cm thick, "
         "hangs 0.35 m below the right-hand ceiling lamp (x = 4.5, on the right as seen from "
         "the front wall) and slides along z from beside the lamp (z = 0.9), under it "
         "(z = 2.5 at t = 1.5 s, tilted 20 degrees about x) to beyond it (z = 4.1), so the "
         "direct light of that lamp on the floor, sofa, cupboard and walls is blocked and "
         "released over the shot. The camera stands in the front right corner so the panel, "
         "both ceiling lamps and the wall lamp are in view. 3 s, 75 frames.")
    s = Scene("light", d, 3.0, 75)
    room_materials(s)
    s.material("wall_lamp_emitter", (0.0, 0.0, 0.0), (30.0, 30.0, 30.0))
    s.material("panel_paint", (0.60, 0.60, 0.58))
    add_room_shell(s)
    add_furniture(s, reading_chair=False)
    for side in ("left", "right"):
        add_ceiling_lamp(s, side)
    # Wall lamp: housing touching the left wall, emitting face 5 mm in front of it.
    s.box("wall_lamp_housing", "lamp_housing_metal", (0.0, 0.76, 2.96), (0.06, 1.24, 3.64))
    s.rect("wall_lamp", "wall_lamp_emitter", "x", 0.065, (0.80, 1.20), (3.00, 3.60), +1,
           emit_normal=(1, 0, 0))
    x = LAMP_X["right"]
    motion = {"keyframes": [
        keyframe(0.0, (x, 2.565, 0.9), 0.0, (1, 0, 0)),
        keyframe(1.5, (x, 2.565, 2.5), 20.0, (1, 0, 0)),
        keyframe(3.0, (x, 2.565, 4.1), 0.0, (1, 0, 0))]}
    s.box("moving_panel", "panel_paint", (-0.5, -0.015, -0.5), (0.5, 0.015, 0.5), motion=motion)
    # From the front right corner: the panel, the right-hand lamp and the wall lamp in view.
    s.set_camera((5.6, 1.7, 4.9), (2.2, 1.2, 1.4), 80)
    return s

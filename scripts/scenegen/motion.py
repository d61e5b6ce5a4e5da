"""Rigid motion, as SPEC section 1 defines it: x(t) = R(t) x + T(t), T linear, R by slerp.

Keyframes, the pose at a time, and the walking actors' paths."""

import math

from .vectors import add, length, mul, normalized, quat_from_axis_angle, quat_slerp, sub


def keyframe(time, translate, degrees=0.0, axis=(0.0, 1.0, 0.0)):
    return {"time": float(time), "translate": [float(c) for c in translate],
            "rotate": {"axis": [float(c) for c in axis], "degrees": float(degrees)}}


def pose_at(motion, t):
    """(quaternion, translation) of a motion at time t; identity for a static object."""
    if motion is None:
        return (1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    keys = motion["keyframes"]

    def pose(k):
        r = k.get("rotate", {"axis": [0, 1, 0], "degrees": 0})
        return quat_from_axis_angle(r["axis"], r["degrees"]), tuple(k.get("translate", (0, 0, 0)))

    if t <= keys[0]["time"]:
        return pose(keys[0])
    if t >= keys[-1]["time"]:
        return pose(keys[-1])
    for a, b in zip(keys, keys[1:]):
        if a["time"] <= t <= b["time"]:
            s = (t - a["time"]) / (b["time"] - a["time"]) if b["time"] > a["time"] else 1.0
            qa, ta = pose(a)
            qb, tb = pose(b)
            return quat_slerp(qa, qb, s), add(ta, mul(sub(tb, ta), s))
    raise AssertionError("unreachable")


def heading_degrees(direction):
    """Rotation about +y that turns local +z (an actor's front) toward direction (dx, dz)."""
    return math.degrees(math.atan2(direction[0], direction[1]))


def walking_motion(waypoints, t0, t1):
    """Keyframes walking through waypoints [(x, z), ...] at constant speed over [t0, t1].

    The actor faces along its path: at an inner waypoint it faces the bisector of the incoming
    and outgoing directions, so it turns while it walks. Headings are unwrapped so consecutive
    keyframes differ by less than 180 degrees (slerp takes the short way)."""
    seg = [length((b[0] - a[0], 0.0, b[1] - a[1])) for a, b in zip(waypoints, waypoints[1:])]
    total = sum(seg)
    dirs = [normalized((b[0] - a[0], 0.0, b[1] - a[1])) for a, b in zip(waypoints, waypoints[1:])]
    headings = []
    for i in range(len(waypoints)):
        if i == 0:
            d = dirs[0]
        elif i == len(waypoints) - 1:
            d = dirs[-1]
        else:
            d = normalized(add(dirs[i - 1], dirs[i]))
        h = heading_degrees((d[0], d[2]))
        if headings:
            while h - headings[-1] > 180.0:
                h -= 360.0
            while h - headings[-1] < -180.0:
                h += 360.0
        headings.append(h)
    keys, walked = [], 0.0
    for i, (x, z) in enumerate(waypoints):
        t = t0 + (t1 - t0) * walked / total
        keys.append(keyframe(round(t, 4), (x, 0.0, z), round(headings[i], 3)))
        if i < len(seg):
            walked += seg[i]
    return {"keyframes": keys}


def scale_motion_time(motion, factor):
    keys = []
    for k in motion["keyframes"]:
        k2 = dict(k)
        k2["time"] = round(k["time"] * factor, 6)
        keys.append(k2)
    return {"keyframes": keys}


def forth_and_back(motion, passes):
    """The motion played forward, then backward, and so on, `passes` times in all: pass p runs
    over [p T, (p + 1) T], T the motion's last keyframe time, backward on odd passes."""
    keys = motion["keyframes"]
    period = keys[-1]["time"]
    out = []
    for p in range(passes):
        order = keys if p % 2 == 0 else list(reversed(keys))
        for k in order[1:] if p > 0 else order:
            t = k["time"] if p % 2 == 0 else period - k["time"]
            k2 = dict(k)
            k2["time"] = round(p * period + t, 6)
            out.append(k2)
    return {"keyframes": out}

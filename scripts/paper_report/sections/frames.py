"""Section 8: the representative frames rendered side by side, and which frames to render."""

import os

from ..reports import frame_path, movie_path
from ..text import percent

INTRODUCTION = (
    "Left to right: frame by frame, space-time, and their absolute difference "
    "(times 4, before the same exposure), rendered with `strad render "
    "--side-by-side --smooth` at 320 x 240 from the solutions that the sweep's runs at the "
    "bench's eps saved (`strad solve --save-solution`, `strad render --solution`). The frames "
    "are where the modes differ most and one from the middle of the animation.\n\n")


MOVIES = (
    "Every frame, side by side as in section 8 (frame by frame | space-time | difference, on "
    "one colour scale over the animation, 160 x 120 a panel, `strad render --side-by-side "
    "--smooth --movie`; animated PNGs, which a browser plays): "
    "%s.\n\n")


def movie_links(reports, scenes):
    """The sentence linking the scenes' movies that exist, or "" when none does."""
    links = ["[%s](%s)" % (scene.upper(), os.path.relpath(movie_path(reports, scene), reports))
             for scene in scenes if os.path.exists(movie_path(reports, scene))]
    return MOVIES % ", ".join(links) if links else ""


def pick_frames(bench):
    """The frame where the two modes differ most, and one from the middle of the animation
    (or a quarter from an end) far enough from it to show something else."""
    errors = bench["comparison"]["error"]["per_frame"]
    n = len(errors)
    worst = max(range(n), key=lambda k: errors[k])
    other = next(k for k in (n // 2, n // 4, 3 * n // 4, 0) if abs(k - worst) >= n // 8)
    return sorted({worst, other})


def section_frames(reports, benches):
    out = ["\n## 8. Representative frames (the paper's Fig. 4)\n\n", INTRODUCTION]
    found = False
    for scene, r in benches:
        errors = r["comparison"]["error"]["per_frame"]
        for frame in range(r["frames"]):
            path = frame_path(reports, scene, frame)
            if os.path.exists(path):
                found = True
                out.append("%s, frame %d (difference %s):\n\n![%s frame %d](%s)\n\n" % (
                    scene.upper(), frame, percent(errors[frame]), scene, frame,
                    os.path.relpath(path, reports)))
    if not found:
        out.append("Not rendered.\n")
    out.append(movie_links(reports, [scene for scene, _ in benches]))
    return out

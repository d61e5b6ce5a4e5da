// How space-time splits a long animation into windows (the paper's future work: memory reclaimed
// as time advances, docs/formulation.md section 10): consecutive windows of whole frames, each
// solved as a space-time hierarchy of its own and freed before the next, so that memory follows
// the window rather than the animation.
#pragma once

#include <vector>

#include "solver/hr/hierarchy.h"

namespace strad {

// An animation longer than this many frames is solved in windows unless --window-frames says
// otherwise; windows then hold at most kLongAnimationWindow frames (docs/measurements,
// "windowed solves").
inline constexpr int kLongAnimationFrames = 300;
inline constexpr int kLongAnimationWindow = 150;

// The window length a space-time solve of `frames` frames takes: `given` (0 for the whole
// animation in one) where the user gave one, else kLongAnimationWindow for a long animation and
// the whole one otherwise. A window that holds the animation is the whole one: 0.
int resolvedWindowFrames(int given, bool wasGiven, int frames);

// [0, frames) as consecutive windows of at most windowFrames frames (0: one window), their
// lengths as equal as whole frames allow: the longest is one frame longer than the shortest, at
// most.
std::vector<FrameWindow> frameWindows(int frames, int windowFrames);

}  // namespace strad

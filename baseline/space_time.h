// The space-time mode (SPEC "--mode spacetime"): one hierarchy over the whole animation, its
// elements split in space or in time (Damez & Sillion 1999).
#pragma once

#include "solver/hr/solve_setup.h"

namespace strad {

// One HierarchicalSolver over every frame, or one per window (settings.windowFrames), each freed
// before the next; the observer hears each converged hierarchy with its window.
Solution solveSpaceTime(const SolveSetup& setup, const Progress& progress = {},
                        const SolutionObserver& observer = {});

}  // namespace strad

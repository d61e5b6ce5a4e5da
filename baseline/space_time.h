// The space-time mode (SPEC "--mode spacetime"): one hierarchy over the whole animation, its
// elements split in space or in time (Damez & Sillion 1999).
#pragma once

#include "solver/hr/solve_setup.h"

namespace strad {

// One HierarchicalSolver over every frame; the observer hears the converged hierarchy once.
Solution solveSpaceTime(const SolveSetup& setup, const Progress& progress = {},
                        const SolutionObserver& observer = {});

}  // namespace strad

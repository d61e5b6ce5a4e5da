// What both drivers do around a solver over a window of frames: progress told as the
// animation's, and the converged window's results added to the solution.
#pragma once

#include "solver/hr/solve_setup.h"

namespace strad {

// The progress of a solver over `window`, with the frames fields set for an animation of
// `frames`; none where `progress` is none.
Progress progressOfWindow(const Progress& progress, FrameWindow window, int frames);

// The solution of a solve in `mode` before any window: its objects and settings.
Solution startSolution(const SolveSetup& setup, Mode mode);

// Adds a converged window's times, counts, peak bytes, convergence and per-frame radiosities
// to `solution`.
void addWindow(Solution& solution, const HierarchicalSolver& solver, FrameWindow window);

}  // namespace strad

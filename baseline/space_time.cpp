#include "baseline/space_time.h"

#include <algorithm>

#include "baseline/solve_window.h"
#include "solver/hr/frame_windows.h"

namespace strad {

Solution solveSpaceTime(const SolveSetup& setup, const Progress& progress,
                        const SolutionObserver& observer) {
  const SolverSettings& settings = setup.settings(Mode::SpaceTime);
  const std::vector<FrameWindow> windows = frameWindows(setup.frames(), settings.windowFrames);
  // One window is the whole animation: the setup's structures, which a bench shares with frame
  // by frame. In several, each window builds its own, freed with its hierarchy before the next:
  // memory follows the window, not the animation.
  const bool whole = windows.size() == 1;
  const double setupSeconds = whole ? setup.buildSeconds() : setup.placementSeconds();
  const auto start = Clock::now();
  Solution solution = startSolution(setup, Mode::SpaceTime);
  for (const FrameWindow window : windows) {
    const std::unique_ptr<WindowStructures> own = whole ? nullptr : setup.structuresFor(window);
    const WindowStructures& structures = whole ? setup.wholeAnimation() : *own;
    HierarchicalSolver solver(setup.placement(), structures.oracle(), settings, window);
    solver.solve(progressOfWindow(progress, window, setup.frames()));
    addWindow(solution, solver, window);
    solution.visibilityBytes = std::max(solution.visibilityBytes, structures.bytes());
    if (own) solution.timing.direct_s += own->buildSeconds();
    if (observer) observer(solver, window);
  }
  solution.timing.total_s = setupSeconds + secondsSince(start);
  solution.timing.direct_s += setupSeconds;
  return solution;
}

}  // namespace strad

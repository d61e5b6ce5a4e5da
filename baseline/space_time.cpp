#include "baseline/space_time.h"

#include "baseline/solve_window.h"
#include "solver/hr/frame_windows.h"

namespace strad {

Solution solveSpaceTime(const SolveSetup& setup, const Progress& progress,
                        const SolutionObserver& observer) {
  const auto start = Clock::now();
  const SolverSettings& settings = setup.settings(Mode::SpaceTime);
  Solution solution = startSolution(setup, Mode::SpaceTime);
  // Each window's hierarchy is freed before the next is built.
  for (const FrameWindow window : frameWindows(setup.frames(), settings.windowFrames)) {
    HierarchicalSolver solver(setup.placement(), setup.oracle(), settings, window);
    solver.solve(progressOfWindow(progress, window, setup.frames()));
    addWindow(solution, solver, window);
    if (observer) observer(solver, window);
  }
  solution.timing.total_s = setup.buildSeconds() + secondsSince(start);
  solution.timing.direct_s += setup.buildSeconds();
  return solution;
}

}  // namespace strad

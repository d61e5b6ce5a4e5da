#include "baseline/space_time.h"

#include "baseline/solve_window.h"

namespace strad {

Solution solveSpaceTime(const SolveSetup& setup, const Progress& progress,
                        const SolutionObserver& observer) {
  const auto start = Clock::now();
  const FrameWindow all{0, setup.frames()};
  const SolverSettings& settings = setup.settings(Mode::SpaceTime);
  HierarchicalSolver solver(setup.placement(), setup.oracle(), settings, all);
  solver.solve(progressOfWindow(progress, all, setup.frames()));
  Solution solution = emptySolution(Mode::SpaceTime, setup.placement(), settings);
  addWindow(solution, solver, all);
  solution.timing.total_s = setup.buildSeconds() + secondsSince(start);
  if (observer) observer(solver, all);
  return solution;
}

}  // namespace strad

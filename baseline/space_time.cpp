#include "baseline/space_time.h"

#include <malloc.h>

#include <algorithm>

#include "baseline/solve_window.h"
#include "solver/hr/frame_windows.h"
#include "solver/util/error.h"

namespace strad {

Solution solveSpaceTime(const SolveSetup& setup, const Progress& progress,
                        const SolutionObserver& observer) {
  const SolverSettings& settings = setup.settings(Mode::SpaceTime);
  const std::vector<FrameWindow> planned = frameWindows(setup.frames(), settings.windowFrames);
  // One window is the whole animation: the setup's structures, which a bench shares with frame
  // by frame. In several, each window builds its own, freed with its hierarchy before the next:
  // memory follows the window, not the animation.
  const bool whole = planned.size() == 1;
  const double setupSeconds = whole ? setup.buildSeconds() : setup.placementSeconds();
  const auto start = Clock::now();
  Solution solution = startSolution(setup, Mode::SpaceTime);
  // Last first. A window that reaches --max-memory is freed and solved again as two halves,
  // down to one frame (docs/formulation.md section 10); its time counts, its work does not.
  std::vector<FrameWindow> pending(planned.rbegin(), planned.rend());
  std::vector<FrameWindow> solved;
  while (!pending.empty()) {
    const FrameWindow window = pending.back();
    pending.pop_back();
    const bool shared = whole && window.count() == setup.frames();
    std::unique_ptr<WindowStructures> own;
    const WindowStructures* structures = nullptr;
    std::unique_ptr<HierarchicalSolver> solver;
    try {
      if (!shared) own = setup.structuresFor(window);
      structures = shared ? &setup.wholeAnimation() : own.get();
      solver = std::make_unique<HierarchicalSolver>(setup.placement(), structures->oracle(),
                                                    settings, window);
      solver->solve(progressOfWindow(progress, window, setup.frames()));
    } catch (const ResourceError&) {
      if (settings.maxMemoryBytes == 0 || window.count() == 1) throw;
      // What the window held goes back to the system, or the halves' checks of the resident
      // set would find it still there.
      solver.reset();
      own.reset();
      ::malloc_trim(0);
      const int middle = window.begin + window.count() / 2;
      pending.push_back({middle, window.end});
      pending.push_back({window.begin, middle});
      continue;
    }
    addWindow(solution, *solver, window);
    solution.visibilityBytes = std::max(solution.visibilityBytes, structures->bytes());
    if (own) solution.timing.direct_s += own->buildSeconds();
    if (observer) observer(*solver, window);
    solved.push_back(window);
  }
  if (solved.size() != planned.size()) solution.cappedWindows = solved;
  solution.timing.total_s = setupSeconds + secondsSince(start);
  solution.timing.direct_s += setupSeconds;
  return solution;
}

}  // namespace strad

#include "baseline/solve.h"

namespace strad {

Solution solve(const SolveSetup& setup, Mode mode, const Progress& progress,
               const SolutionObserver& observer) {
  return mode == Mode::SpaceTime ? solveSpaceTime(setup, progress, observer)
                                 : solveFrameByFrame(setup, progress, observer);
}

}  // namespace strad

// What pops where a point's time leaf changes (docs/formulation.md 8.6): at the boundary m
// between frames m - 1 and m, J_m = B_L2(m - 1/2) - B_L1(m - 1/2), the step of the
// reconstruction minus the leaves' own change over that frame (0 inside a leaf). Between
// hierarchies (every frame of frame by frame, the seam of two windows) it is the whole change
// B(m) - B(m - 1), real change included: flicker judges that.
#pragma once

#include <vector>

#include "solver/analysis/evaluation_grid.h"
#include "solver/analysis/radiosity_difference.h"

namespace strad {

class TemporalJumps {
 public:
  // `referenceFrames` increasing from 0, as a reference holds them; `grid` must outlive this.
  TemporalJumps(const EvaluationGrid& grid, std::vector<int> referenceFrames);

  // A solve's observer (SolutionObserver): the boundaries the hierarchy answers, and the one
  // between it and the hierarchy before.
  void observe(const Hierarchy& hierarchy, FrameWindow window);

  // Per reference frame r, over the boundaries m with k_r < m <= k_{r+1} (the last reference
  // frame's reaching the animation's end): sqrt(sum w J_r^2 / sum w |R_r|^2) over the
  // non-emitting points, J_r(x) the largest |J_m(x)| (RGB norm) and R_r the reference's values
  // at k_r; its mean and max over the reference frames.
  RadiosityDifference relativeTo(const std::vector<std::vector<Rgb>>& reference) const;

 private:
  // The reference frame whose window holds boundary m; -1 before the first.
  int windowOf(int m) const;
  void note(int m, size_t point, const glm::dvec3& jump);

  const EvaluationGrid* grid_;
  std::vector<int> frames_;
  std::vector<std::vector<double>> largest_;  // [r][point], |J|
  std::vector<Rgb> last_;                     // the values at the last frame observed
  int lastFrame_ = -1;
};

}  // namespace strad

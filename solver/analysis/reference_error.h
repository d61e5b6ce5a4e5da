// How far a solution is from a converged reference (SPEC section 5), on the reference's
// evaluation grid at the reference's frames, over the faces that do not emit: a lamp's
// radiosity is mostly its own emission, which every solution gets right, and would dominate
// the norm.
#pragma once

#include <optional>

#include "solver/analysis/grid_frames.h"

namespace strad {

struct ReferenceError {
  // Per reference frame, sqrt(sum w |B - R|^2 / sum w |R|^2): the leaf values (the solution as
  // the solver holds it) against the reference's leaf values.
  RadiosityDifference error;
  // The same between the smooth reconstructions (what `strad render --smooth` shows).
  RadiosityDifference smoothError;
  // What pops in an animation, beside what is biased: for each pair of consecutive reference
  // frames (j, j+1), sqrt(sum w |dB - dR|^2 / sum w (|R_j|^2 + |R_j+1|^2) / 2), with dB and dR
  // the changes of the solution and of the reference from frame j to j+1; then the RMS over the
  // pairs. 0 for a steady bias (B = R + c), 2x for a solution alternating R (1 +- x) about a
  // still reference; 0 with fewer than two reference frames. A pair whose reference is black at
  // both frames counts as RelativeRms counts a black reference: 0 when the solution does not
  // change between them, 1 (all error) when it does.
  double flicker = 0;
  // What pops where a point's time leaf changes, relative to the reference
  // (analysis/temporal_jump.h); measured by a judged solve, absent from a reference's
  // self-error and from reports before it.
  std::optional<RadiosityDifference> temporalJump;
};

// Throws std::invalid_argument when `solution` is not sampled at the reference's frames on
// the same grid.
ReferenceError errorAgainstReference(const EvaluationGrid& grid, const GridFrames& reference,
                                     const GridFrames& solution);

// The flicker of `solution` against `reference` (one vector of grid values per reference
// frame), over the non-emitting points, as defined in ReferenceError.
double flicker(const EvaluationGrid& grid, const std::vector<std::vector<Rgb>>& reference,
               const std::vector<std::vector<Rgb>>& solution);

}  // namespace strad

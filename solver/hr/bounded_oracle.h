// BF errors as bounds shared among the links that reach a receiver ("bounded"), after
// Lischinski, Tampieri and Greenberg, "Combining hierarchical radiosity and discontinuity
// meshing" (SIGGRAPH 1993) and "Bounds and error estimates for radiosity" (SIGGRAPH 1994):
// a receiver's radiosity is off by at most the sum of the errors of the links reaching it and
// its ancestors, so besides BF's own test a link is refined while that sum exceeds the
// tolerance and the link carries more than an equal share of it. Per-link BF lets many links each
// just under the threshold add up (a shadow that leaks into the frames next to it, or a wall lit by
// many coarse links); this spends the same tolerance on the receiver as a whole.
#pragma once

#include "solver/hr/bf_oracle.h"

namespace strad {

class BoundedOracle : public BfOracle {
 public:
  BoundedOracle(const Visibility& visibility, const SolverSettings& settings);
  bool mustRefine(double error, double tolerance, double brightest,
                  const ReceiverBudget& receiver) const override;
  bool needsReceiverBudget() const override { return true; }

 private:
  static constexpr double kShareFloor = 8;
};

}  // namespace strad

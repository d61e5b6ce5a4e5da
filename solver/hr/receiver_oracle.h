// BF against the receiver's own radiosity ("bf-receiver"): a link is refined while the error
// it makes in its receiver exceeds eps times the receiver's radiosity (rather than the
// brightest in the scene), with a floor at a share of the brightest. Dim receivers, and
// moving ones whose light the brightest surfaces dwarf, are then refined to the same relative
// accuracy as bright ones: the relative RMS error strad is judged on weighs every surface so.
#pragma once

#include "solver/hr/bf_oracle.h"

namespace strad {

class ReceiverOracle : public BfOracle {
 public:
  // Receivers dimmer than this share of the brightest radiosity are judged against it.
  static constexpr double kFloor = 0.01;

  ReceiverOracle(const Visibility& visibility, const SolverSettings& settings);
  bool mustRefine(double error, double tolerance, double brightest,
                  const ReceiverBudget& receiver) const override;
  bool needsReceiverBudget() const override { return true; }
};

}  // namespace strad

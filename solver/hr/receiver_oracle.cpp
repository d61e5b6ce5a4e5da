#include "solver/hr/receiver_oracle.h"

#include <algorithm>

namespace strad {

ReceiverOracle::ReceiverOracle(const Visibility& visibility, const SolverSettings& settings)
    : BfOracle(visibility, settings, {"bf-receiver"}) {}

bool ReceiverOracle::mustRefine(double error, double tolerance, double brightest,
                                const ReceiverBudget& receiver) const {
  if (!(brightest > 0)) return false;
  const double scale = std::max(receiver.radiosity, kFloor * brightest) / brightest;
  return error > tolerance * scale;
}

}  // namespace strad

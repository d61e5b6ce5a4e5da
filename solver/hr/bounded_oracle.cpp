#include "solver/hr/bounded_oracle.h"

namespace strad {

BoundedOracle::BoundedOracle(const Visibility& visibility, const SolverSettings& settings)
    : BfOracle(visibility, settings, {"bounded"}) {}

bool BoundedOracle::mustRefine(double error, double tolerance, double brightest,
                               const ReceiverBudget& receiver) const {
  if (receiver.totalError <= tolerance) return false;
  return error > tolerance / double(receiver.links > 0 ? receiver.links : 1);
}

}  // namespace strad

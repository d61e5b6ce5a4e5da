#include "solver/hr/bounded_oracle.h"

#include <algorithm>

namespace strad {

BoundedOracle::BoundedOracle(const Visibility& visibility, const SolverSettings& settings)
    : BfOracle(visibility, settings, {"bounded"}) {}

bool BoundedOracle::mustRefine(double error, double tolerance, double brightest,
                               const ReceiverBudget& receiver) const {
  if (error > tolerance) return true;
  if (receiver.totalError <= tolerance || receiver.links == 0) return false;
  // Of a receiver whose links' errors add up beyond the tolerance, the links above the mean
  // share; never below tolerance / kShareFloor, since within a pass the children of a refined
  // link still see the budget their receiver had before it.
  return error > std::max(receiver.totalError / receiver.links, tolerance / kShareFloor);
}

}  // namespace strad

#include "solver/hr/link_transport.h"

#include <algorithm>

#include "solver/hr/oracle.h"

namespace strad {

Link linkFromEstimate(uint32_t receiver, uint32_t sender, const LinkEstimate& estimate,
                      double receiverReflectance, bool spaceSplittable, bool timeSplittable) {
  const double space = spaceSplittable ? estimate.spaceError : 0.0,
               time = timeSplittable ? estimate.timeError : 0.0;
  return Link{receiver, sender, float(estimate.formFactor),
              Link::signedError(receiverReflectance * std::max(space, time), time > space)};
}

}  // namespace strad

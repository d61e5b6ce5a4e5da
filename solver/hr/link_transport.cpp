#include "solver/hr/link_transport.h"

#include <algorithm>

#include "solver/hr/oracle.h"

namespace strad {

TransportedLine transportedLine(const Link& link, float formFactorSlope,
                                const Hierarchy& hierarchy) {
  const FrameSpan r = hierarchy[link.receiver].frames(), s = hierarchy[link.sender].frames();
  const int shared = overlapOf(r, s).count();
  // The link stores F = m g0 / n_r (section 2's form factor); g0 is the line's value at the
  // centre of the shared frames.
  const double g0 = double(link.formFactor) * r.count() / shared;
  const LinkMoments m = linkMoments(r, s, g0, formFactorSlope);
  const glm::dvec3 b0(hierarchy[link.sender].radiosity), b1(hierarchy.slope(link.sender));
  TransportedLine line;
  line.mean = (m.m00 * b0 + m.m01 * b1) / double(r.count());
  if (r.count() > 1) line.slope = (m.m10 * b0 + m.m11 * b1) / r.slopeNorm();
  return line;
}

double errorInReceiver(const Link& link, const Hierarchy& hierarchy) {
  return maxComponent(senderDeviation(link, hierarchy, glm::dvec3(0.0))) * link.errorMagnitude();
}

glm::dvec3 senderDeviation(const Link& link, const Hierarchy& hierarchy, const glm::dvec3& c) {
  if (!hierarchy.hasSlopes()) return glm::abs(glm::dvec3(hierarchy[link.sender].radiosity) - c);
  const FrameSpan shared =
      overlapOf(hierarchy[link.receiver].frames(), hierarchy[link.sender].frames());
  return glm::max(glm::abs(glm::dvec3(hierarchy.radiosityAt(link.sender, shared.begin)) - c),
                  glm::abs(glm::dvec3(hierarchy.radiosityAt(link.sender, shared.end - 1)) - c));
}

MadeLink linkFromEstimate(uint32_t receiver, uint32_t sender, const LinkEstimate& estimate,
                          double receiverReflectance, bool spaceSplittable, bool timeSplittable) {
  const double space = spaceSplittable ? estimate.spaceError : 0.0,
               time = timeSplittable ? estimate.timeError : 0.0;
  return {Link{receiver, sender, float(estimate.formFactor),
               Link::signedError(receiverReflectance * std::max(space, time), time > space)},
          float(estimate.formFactorSlope)};
}

}  // namespace strad

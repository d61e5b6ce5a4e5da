// How a link carries light from its sender to its receiver, and the error it makes there: what
// gather adds to the receiver per link, the error refinement weighs, and the link an oracle's
// estimate makes. Gather (hr/linear_solve.h) and refinement (hr/refiner.h) both go through
// these functions and nothing else does this arithmetic, so that this is the one unit a richer
// transport extends: a link carrying a mean and a slope in time (a 2x2 transport between
// linear time bases), or light between clusters.
//
// Under the constant time basis a link transports its sender's mean radiosity with one form
// factor. Under the linear basis it transports the sender's mean and slope to the receiver's,
// through the 2x2 moments of a form factor linear over the frames both cover
// (docs/formulation.md, section 8.3).
#pragma once

#include <cstdint>

#include "solver/hr/hierarchy.h"
#include "solver/hr/link.h"

namespace strad {

struct LinkEstimate;  // hr/oracle.h

// F * B_sender, in double: what gather adds to the receiver's sum (the constant basis).
inline glm::dvec3 transportedLight(const Link& link, const Hierarchy& hierarchy) {
  return double(link.formFactor) * glm::dvec3(hierarchy[link.sender].radiosity);
}

// What gather adds to the receiver's mean and slope under the linear basis, given the slope of
// the link's form factor per frame.
struct TransportedLine {
  glm::dvec3 mean{0.0}, slope{0.0};
};
TransportedLine transportedLine(const Link& link, float formFactorSlope,
                                const Hierarchy& hierarchy);

// |error| times the sender's radiosity (its largest over the frames both cover): the error the
// link makes in its receiver.
double errorInReceiver(const Link& link, const Hierarchy& hierarchy);

// How far the sender's radiosity strays from `c` over the frames both cover, per channel: its
// mean's distance under the constant basis, the larger at the two end frames (where a line's
// extremes are) under the linear basis.
glm::dvec3 senderDeviation(const Link& link, const Hierarchy& hierarchy, const glm::dvec3& c);

// A bound on the light the link misses in its receiver (before the receiver's reflectance) by
// carrying its sender's mean, `senderSpread` bounding how far the sender's descendants stray
// from that mean.
inline double senderSpreadInReceiver(const Link& link, float senderSpread) {
  return double(senderSpread) * double(link.formFactor);
}

// The link receiver <- sender of an estimate: its form factor, and as its error the estimate's
// larger error times the receiver's reflectance, counting only the errors a split can still
// reduce (in space, in time).
MadeLink linkFromEstimate(uint32_t receiver, uint32_t sender, const LinkEstimate& estimate,
                          double receiverReflectance, bool spaceSplittable, bool timeSplittable);

}  // namespace strad

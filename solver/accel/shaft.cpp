#include "solver/accel/shaft.h"

#include <cmath>

namespace strad {

namespace {

// Coordinates within this fraction of the shaft's size of its boundary lie on it.
constexpr double kOnBoundary = 1e-9;

}  // namespace

Shaft::Shaft(const BoundingBox& boxA, const BoundingBox& boxB) {
  box_ = boxA;
  box_.extend(boxB);
  const Vec3 extent = box_.hi - box_.lo;
  // Touching is rounding, not geometry.
  const double tolerance = kOnBoundary * glm::max(extent.x, glm::max(extent.y, extent.z));
  inner_.lo = box_.lo + tolerance;
  inner_.hi = box_.hi - tolerance;
  // Along each pair of axes (i, j), at each corner (si, sj) of the union's box: where one box
  // alone bounds the union along i and the other alone along j, the plane through their two
  // edges at that corner (both parallel to the third axis) cuts the union's corner off.
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      for (int corner = 0; corner < 4; ++corner) {
        const bool hiI = corner & 1, hiJ = corner & 2;
        const double ai = hiI ? boxA.hi[i] : boxA.lo[i], bi = hiI ? boxB.hi[i] : boxB.lo[i];
        const double aj = hiJ ? boxA.hi[j] : boxA.lo[j], bj = hiJ ? boxB.hi[j] : boxB.lo[j];
        const double si = hiI ? 1.0 : -1.0, sj = hiJ ? 1.0 : -1.0;
        // Which box sticks out further along i and along j, in this corner's directions.
        const double outI = si * (ai - bi), outJ = sj * (aj - bj);
        if (!((outI > 0 && outJ < 0) || (outI < 0 && outJ > 0))) continue;
        // The line through (ai, aj) and (bi, bj) in the (i, j) plane; the outward normal points
        // to the corner.
        Vec3 normal(0.0);
        normal[i] = bj - aj;
        normal[j] = ai - bi;
        if (normal[i] * si + normal[j] * sj < 0) normal = -normal;
        const double slack = tolerance * (std::abs(normal[i]) + std::abs(normal[j]));
        planes_[size_t(planeCount_++)] = {normal, normal[i] * ai + normal[j] * aj - slack};
      }
}

bool Shaft::outsidePlanes(const BoundingBox& b) const {
  for (int p = 0; p < planeCount_; ++p) {
    const Plane& plane = planes_[size_t(p)];
    // The box's corner furthest inside the plane.
    const Vec3& n = plane.normal;
    const double inner = n.x * (n.x > 0 ? b.lo.x : b.hi.x) + n.y * (n.y > 0 ? b.lo.y : b.hi.y) +
                         n.z * (n.z > 0 ? b.lo.z : b.hi.z);
    if (inner >= plane.offset) return true;
  }
  return false;
}

}  // namespace strad

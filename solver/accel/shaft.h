// The shaft between two convex polygons (Haines and Wallace, "Shaft culling for efficient
// ray-cast radiosity", EGWR 1991): the bounding box of both, cut by the planes that join the
// edges of their own boxes where one box sticks out past the other. It holds the convex hull
// of the two polygons, so it holds every segment from a point of one to a point of the other:
// a face outside it cannot block the link, and a link whose shaft no face enters is fully
// visible without a ray. Built and tested in a few hundred operations.
#pragma once

#include <array>

#include "solver/util/bounding_box.h"

namespace strad {

class Shaft {
 public:
  Shaft(const Polygon& a, const Polygon& b) : Shaft(boxOf(a), boxOf(b)) {}
  // Between two boxes (those the elements of a link sweep over frames, say): it holds every
  // segment from a point of one to a point of the other.
  Shaft(const BoundingBox& a, const BoundingBox& b);

  const BoundingBox& box() const { return box_; }
  // True when the box lies outside the shaft (touching counts as outside): nothing inside it
  // can block a segment of the shaft.
  bool excludes(const BoundingBox& b) const { return outsideBox(b) || outsidePlanes(b); }
  // The two halves of the test: outside the shaft's box (a few comparisons, enough to prune a
  // hierarchy of boxes), and outside one of its planes.
  bool outsideBox(const BoundingBox& b) const {
    return b.hi.x <= inner_.lo.x || b.hi.y <= inner_.lo.y || b.hi.z <= inner_.lo.z ||
           b.lo.x >= inner_.hi.x || b.lo.y >= inner_.hi.y || b.lo.z >= inner_.hi.z;
  }
  bool outsidePlanes(const BoundingBox& b) const;

 private:
  // dot(normal, x) <= offset inside; the normal lies in the plane of two axes.
  static BoundingBox boxOf(const Polygon& p) {
    BoundingBox b;
    b.extend(p);
    return b;
  }
  struct Plane {
    Vec3 normal;
    double offset;  // less the tolerance: a box touching the plane counts as outside
  };
  static constexpr int kMaxPlanes = 12;  // 3 pairs of axes, 4 corners each
  std::array<Plane, kMaxPlanes> planes_;
  int planeCount_ = 0;
  BoundingBox box_;
  BoundingBox inner_;  // box_ shrunk by the tolerance: boxes that touch it are outside
};

}  // namespace strad

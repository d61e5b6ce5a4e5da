#include "solver/util/geometry.h"

#include <cmath>

namespace strad {

Vec3 Polygon::centroid() const {
  Vec3 sum(0.0);
  for (int i = 0; i < count; ++i) sum += vertices[i];
  return sum / double(count);
}

Vec3 newellVector(std::span<const Vec3> loop) {
  Vec3 n(0.0);
  for (size_t i = 1; i + 1 < loop.size(); ++i)
    n += glm::cross(loop[i] - loop[0], loop[i + 1] - loop[0]);
  return n;
}

Vec3 Polygon::normal() const {
  return glm::normalize(newellVector({vertices.data(), size_t(count)}));
}

double Polygon::area() const {
  return 0.5 * glm::length(newellVector({vertices.data(), size_t(count)}));
}

double Polygon::boundingRadius() const {
  const Vec3 c = centroid();
  double r = 0;
  for (int i = 0; i < count; ++i) r = glm::max(r, glm::length(vertices[i] - c));
  return r;
}

// True when part of `b` lies strictly in front of `a`'s plane.
static bool partlyInFront(const Polygon& a, const Polygon& b) {
  const Vec3 n = a.normal(), c = a.centroid();
  const double scale = 1e-9 * std::sqrt(a.area() + b.area());
  for (int i = 0; i < b.count; ++i)
    if (glm::dot(b.vertices[i] - c, n) > scale) return true;
  return false;
}

bool faceEachOther(const Polygon& a, const Polygon& b) {
  return partlyInFront(a, b) && partlyInFront(b, a);
}

}  // namespace strad

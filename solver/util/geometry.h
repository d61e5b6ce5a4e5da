// Basic geometric types shared by the whole solver.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <span>

namespace strad {

using Vec3 = glm::dvec3;
using Vec2 = glm::dvec2;
// Colours are linear RGB; storage in the hierarchy is single precision.
using Rgb = glm::vec3;

// Twice the vector area of a loop of vertices (Newell's method), summed relative to its first
// vertex: far from the origin, products of absolute coordinates would cancel away the area.
Vec3 newellVector(std::span<const Vec3> loop);

// A planar convex polygon in world space: a triangle (count 3) or a quad (count 4).
// Its front is the side from which the vertices run counter-clockwise.
struct Polygon {
  std::array<Vec3, 4> vertices{};
  int count = 0;

  Vec3 centroid() const;
  // Unit normal on the front side (Newell's method, robust for slightly non-planar input).
  Vec3 normal() const;
  double area() const;
  // The largest distance from the centroid to a vertex.
  double boundingRadius() const;
};

// True when part of each lies strictly in front of the other's plane: light can pass between
// their fronts.
bool faceEachOther(const Polygon& a, const Polygon& b);

// A ray with an origin and a direction of unit length.
struct Ray {
  Vec3 origin, direction;
};

// The bilinear map of the unit square onto four corners: (0,0) -> c[0], (1,0) -> c[1],
// (1,1) -> c[2], (0,1) -> c[3]. Quad faces are parametrised by it.
template <typename V>
[[gnu::always_inline]] inline V bilinear(const std::array<V, 4>& c, const Vec2& uv) {
  return (1 - uv.x) * (1 - uv.y) * c[0] + uv.x * (1 - uv.y) * c[1] + uv.x * uv.y * c[2] +
         (1 - uv.x) * uv.y * c[3];
}

inline double maxComponent(const glm::dvec3& v) {
  return glm::max(v.x, glm::max(v.y, v.z));
}

// v / |v| for any finite v other than 0: scaled by its largest component first, so that tiny
// vectors normalize without underflow and huge ones without overflow.
inline Vec3 unitVector(const Vec3& v) {
  return glm::normalize(v / maxComponent(glm::abs(v)));
}

inline float maxAbs(const Rgb& c) {
  return glm::max(glm::abs(c.x), glm::max(glm::abs(c.y), glm::abs(c.z)));
}

}  // namespace strad

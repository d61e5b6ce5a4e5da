// The first surface a ray meets at one frame, and where on that face it is: the face's
// parameter point (bilinear (u, v) on quads, barycentric on triangles, as in ParamPolygon), so
// that the hierarchy can be asked for the radiosity there. Embree, one quad geometry holding
// every face placed at the frame.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "solver/scene/placement.h"

namespace strad {

struct SurfaceHit {
  uint32_t face = 0;
  Vec2 uv{0.0};
  double distance = 0;       // along the ray's unit direction
  bool frontFacing = false;  // the ray arrives on the face's front (emitting, reflecting) side
};

class RayCaster {
 public:
  // Throws std::out_of_range for a frame outside the animation.
  RayCaster(const Placement& placement, int frame);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // The nearest hit in front of the origin, if any. Thread-safe. Throws std::invalid_argument
  // for a ray Embree cannot trace (withinEmbreeRange), which the scene's bounds on coordinates
  // rule out for the camera's rays.
  std::optional<SurfaceHit> intersect(const Ray& ray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The parameter point of world point p on (or near) a face polygon: the bilinear map's inverse
// on quads (Newton's method from `guess`, exact for parallelograms), barycentric coordinates on
// triangles; clamped to the face's parameter square.
Vec2 faceParameterOf(const Polygon& face, const Vec3& p, Vec2 guess);

}  // namespace strad

#include "solver/accel/ray_caster.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/accel/embree_device.h"

namespace strad {

namespace {

// Newton steps of the inverse bilinear map: convergence is quadratic from Embree's piecewise
// linear (u, v), so a few reach double precision.
constexpr int kNewtonSteps = 6;

// Solves the 3 x 2 system [du dv] x = r in the least-squares sense.
Vec2 leastSquares(const Vec3& du, const Vec3& dv, const Vec3& r) {
  const double a = glm::dot(du, du), b = glm::dot(du, dv), c = glm::dot(dv, dv);
  const double det = a * c - b * b;
  if (!(std::abs(det) > 0)) return Vec2(0.0);
  const double ru = glm::dot(du, r), rv = glm::dot(dv, r);
  return Vec2(c * ru - b * rv, a * rv - b * ru) / det;
}

}  // namespace

Vec2 faceParameterOf(const Polygon& face, const Vec3& p, Vec2 guess) {
  const auto& v = face.vertices;
  Vec2 uv;
  if (face.count == 3) {
    uv = leastSquares(v[1] - v[0], v[2] - v[0], p - v[0]);
  } else {
    uv = guess;
    for (int i = 0; i < kNewtonSteps; ++i) {
      const Vec3 du = (1 - uv.y) * (v[1] - v[0]) + uv.y * (v[2] - v[3]);
      const Vec3 dv = (1 - uv.x) * (v[3] - v[0]) + uv.x * (v[2] - v[1]);
      uv += leastSquares(du, dv, p - bilinear(face.vertices, uv));
      uv = glm::clamp(uv, Vec2(-0.5), Vec2(1.5));  // keeps a stray step from diverging
    }
  }
  return glm::clamp(uv, Vec2(0.0), Vec2(1.0));
}

struct RayCaster::Impl {
  const Placement* placement = nullptr;
  int frame = 0;
  EmbreeDevice device;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene && !device.failed()) rtcReleaseScene(scene);  // see EmbreeDevice::failed
  }
};

RayCaster::RayCaster(const Placement& placement, int frame) : impl_(std::make_unique<Impl>()) {
  if (frame < 0 || frame >= placement.frames())
    throw std::out_of_range("ray caster: frame " + std::to_string(frame) +
                            " outside the animation");
  impl_->placement = &placement;
  impl_->frame = frame;
  impl_->scene = rtcNewScene(impl_->device.get());
  std::vector<uint32_t> faces(placement.scene().faces.size());
  for (uint32_t f = 0; f < faces.size(); ++f) faces[f] = f;
  if (!faces.empty()) {
    // Face f is primitive f.
    RTCGeometry geometry = newFaceGeometry(impl_->device.get(), placement, faces, {frame});
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl_->scene);
  impl_->device.throwIfError();
}

RayCaster::~RayCaster() = default;

std::optional<SurfaceHit> RayCaster::intersect(const Ray& ray) const {
  RTCRayHit rayHit{};
  // Relative to the scene's centre, as the geometry (newFaceGeometry).
  const Vec3 origin = ray.origin - impl_->placement->centre();
  rayHit.ray.org_x = float(origin.x);
  rayHit.ray.org_y = float(origin.y);
  rayHit.ray.org_z = float(origin.z);
  rayHit.ray.dir_x = float(ray.direction.x);
  rayHit.ray.dir_y = float(ray.direction.y);
  rayHit.ray.dir_z = float(ray.direction.z);
  // Embree would abort the process on a ray beyond its range (withinEmbreeRange).
  for (float c : {rayHit.ray.org_x, rayHit.ray.org_y, rayHit.ray.org_z, rayHit.ray.dir_x,
                  rayHit.ray.dir_y, rayHit.ray.dir_z})
    if (!withinEmbreeRange(c))
      throw std::invalid_argument(
          "ray caster: a ray beyond what Embree traces (not finite, or a coordinate over 1.8e18 "
          "in single precision)");
  rayHit.ray.tnear = 0.0f;
  rayHit.ray.tfar = std::numeric_limits<float>::infinity();
  rayHit.ray.mask = 0xFFFFFFFFu;
  rayHit.ray.time = 0.0f;
  rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(impl_->scene, &context, &rayHit);
  if (rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  SurfaceHit hit;
  hit.face = rayHit.hit.primID;
  hit.distance = rayHit.ray.tfar;
  const Polygon polygon = impl_->placement->facePolygon(hit.face, impl_->frame);
  hit.frontFacing = glm::dot(ray.direction, polygon.normal()) < 0;
  // Embree's quad (u, v) is linear on each triangle half, not the bilinear map: it only
  // starts the inversion, done in double precision against the face itself.
  const Vec3 point = ray.origin + hit.distance * ray.direction;
  hit.uv = faceParameterOf(polygon, point, Vec2(rayHit.hit.u, rayHit.hit.v));
  return hit;
}

}  // namespace strad

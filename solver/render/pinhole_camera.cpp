#include "solver/render/pinhole_camera.h"

#include <cmath>
#include <stdexcept>

namespace strad {

namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

PinholeCamera::PinholeCamera(const Camera& camera, int width, int height)
    : position_(camera.position), width_(width), height_(height) {
  if (width < 1 || height < 1) throw std::invalid_argument("image size below one pixel");
  if (!finite(camera.position) || !finite(camera.lookAt) || !finite(camera.up) ||
      !std::isfinite(camera.fovDegrees))
    throw std::invalid_argument("camera with a non-finite value");
  if (!(camera.fovDegrees > 0 && camera.fovDegrees < 180))
    throw std::invalid_argument("camera field of view outside (0, 180) degrees");
  const Vec3 view = camera.lookAt - camera.position;
  if (!finite(view)) throw std::invalid_argument("camera with a non-finite value");
  if (view == Vec3(0.0)) throw std::invalid_argument("camera looks at its own position");
  if (camera.up == Vec3(0.0)) throw std::invalid_argument("camera up vector of zero length");
  // Unit vectors of any length given (unitVector): a huge or tiny up or view direction would
  // overflow or underflow into rays of NaN.
  forward_ = unitVector(view);
  const Vec3 side = glm::cross(forward_, unitVector(camera.up));
  if (!(glm::length(side) >= 1e-9))
    throw std::invalid_argument("camera up vector along the view direction");
  const double halfHeight = std::tan(0.5 * camera.fovDegrees * M_PI / 180.0);
  const double aspect = double(width) / double(height);
  right_ = glm::normalize(side) * halfHeight * aspect;
  up_ = glm::normalize(glm::cross(side, forward_)) * halfHeight;
}

Ray PinholeCamera::rayThrough(int x, int y) const {
  const double sx = 2.0 * (x + 0.5) / width_ - 1.0;
  const double sy = 1.0 - 2.0 * (y + 0.5) / height_;
  return {position_, glm::normalize(forward_ + sx * right_ + sy * up_)};
}

}  // namespace strad

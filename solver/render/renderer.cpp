#include "solver/render/renderer.h"

#include "solver/accel/ray_caster.h"
#include "solver/analysis/radiosity_lookup.h"
#include "solver/render/pinhole_camera.h"
#include "solver/util/parallel.h"

namespace strad {

Image renderRadiosity(const Hierarchy& hierarchy, const Camera& camera, int frame,
                      const RenderSettings& settings) {
  const PinholeCamera pinhole(camera, settings.width, settings.height);
  const RayCaster caster(hierarchy.placement(), frame);
  const RadiosityLookup lookup(
      hierarchy, settings.continuousTime ? TimeReading::Continuous : TimeReading::Leaves);
  Image image(settings.width, settings.height);
  // Every pixel is computed alone: rows in any order give the same image.
  parallelFor(
      size_t(settings.height),
      [&](size_t y) {
        for (int x = 0; x < settings.width; ++x) {
          const auto hit = caster.intersect(pinhole.rayThrough(x, y));
          if (!hit || !hit->frontFacing) continue;
          image.at(x, y) = settings.smooth ? lookup.smoothRadiosity(hit->face, hit->uv, frame)
                                           : lookup.radiosity(hit->face, hit->uv, frame);
        }
      },
      1);
  return image;
}

}  // namespace strad

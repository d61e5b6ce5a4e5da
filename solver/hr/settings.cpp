#include "solver/hr/settings.h"

#include "solver/scene/placement.h"
#include "solver/scene/scene.h"

namespace strad {

SolverSettings resolvedFor(const SolverSettings& settings, const Scene& scene) {
  double total = 0;
  for (const Face& face : scene.faces) {
    Polygon local;
    local.count = face.vertexCount;
    for (int i = 0; i < face.vertexCount; ++i) local.vertices[i] = face.local[i];
    total += local.area();
  }
  SolverSettings resolved = settings;
  if (settings.minArea > 0)
    resolved.minAreaFraction = total > 0 ? settings.minArea / total : 0.0;
  else
    resolved.minArea = settings.minAreaFraction * total;
  return resolved;
}

SolverSettings withDefaultEps(SolverSettings settings, double fallback) {
  if (!settings.eps) settings.eps = fallback;
  return settings;
}

double spaceTimeDefaultEps(const Placement& placement) {
  return placement.hasRelativeMotion() ? kSpaceTimeEps : kFrameByFrameEps;
}

}  // namespace strad

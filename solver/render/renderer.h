// The solution seen from the scene's camera at one frame: each pixel shows the radiosity of the
// surface point its central ray meets (W/m^2, linear RGB), black where the ray meets nothing
// or the back of a face (radiosity leaves faces on their front side only).
#pragma once

#include "solver/hr/hierarchy.h"
#include "solver/render/image.h"
#include "solver/scene/scene.h"

namespace strad {

struct RenderSettings {
  int width = 640, height = 480;
  // Interpolated between elements (RadiosityLookup::smoothRadiosity) instead of constant per
  // element, the solution as computed.
  bool smooth = false;
  // Continuous in time across time leaves (TimeReading::Continuous) instead of each leaf's own.
  bool continuousTime = false;
};

// `frame` must lie in the hierarchy's window. Deterministic whatever the thread count.
Image renderRadiosity(const Hierarchy& hierarchy, const Camera& camera, int frame,
                      const RenderSettings& settings);

}  // namespace strad

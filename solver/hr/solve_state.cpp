#include "solver/hr/solve_state.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "solver/scene/scene.h"

namespace strad {

SolveState::SolveState(const Placement& placement, const Oracle& oracle, SolverSettings settings,
                       FrameWindow window)
    : oracle(oracle), settings(std::move(settings)), hierarchy(placement, window) {
  if (!this->settings.eps) throw std::logic_error("SolveState: settings not resolved (no eps)");
  const Scene& scene = placement.scene();
  for (uint32_t f = 0; f < scene.faces.size(); ++f) {
    const Material& m = scene.materialOf(f);
    reflectance.push_back(m.reflectance);
    emission.push_back(m.emission);
    maxReflectance = std::max(maxReflectance, maxComponent(m.reflectance));
  }
}

uint64_t SolveState::bytes() const {
  return hierarchy.bytes() + links.size() * sizeof(Link) + radiositySpread.size() * sizeof(float) +
         overlayCover.bytes();
}

}  // namespace strad

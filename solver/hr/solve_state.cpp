#include "solver/hr/solve_state.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "solver/scene/scene.h"

namespace strad {

SolveState::SolveState(const Placement& placement, const Oracle& oracle, SolverSettings settings,
                       FrameWindow window)
    : oracle(oracle),
      settings(std::move(settings)),
      hierarchy(placement, window, this->settings.timeBasis.value(), this->settings.clustering) {
  if (!this->settings.eps) throw std::logic_error("SolveState: settings not resolved (no eps)");
  const Scene& scene = placement.scene();
  for (uint32_t f = 0; f < scene.faces.size(); ++f) {
    const Material& m = scene.materialOf(f);
    reflectance.push_back(m.reflectance);
    emission.push_back(m.emission);
    maxReflectance = std::max(maxReflectance, maxComponent(m.reflectance));
  }
  const ClusterTree& clusters = hierarchy.clusters();
  for (uint32_t c = 0; c < clusters.size(); ++c) {
    const uint32_t e = hierarchy.rootCount() + c;
    double rho = 0, shine = 0;
    for (const ClusterTree::Member* m = clusters.facesBegin(e); m != clusters.facesEnd(e); ++m) {
      rho = std::max(rho, maxComponent(reflectance[m->face]));
      shine = std::max(shine, maxComponent(emission[m->face]));
    }
    clusterReflectance.push_back(rho);
    clusterMaySend.push_back(rho > 0 || shine > 0);
  }
}

void SolveState::appendLink(const MadeLink& made) {
  links.push_back(made.link);
  if (hierarchy.hasSlopes()) formFactorSlopes.push_back(made.formFactorSlope);
}

void SolveState::setLink(uint32_t slot, const MadeLink& made) {
  links[slot] = made.link;
  if (hierarchy.hasSlopes()) formFactorSlopes[slot] = made.formFactorSlope;
}

void SolveState::removeLinks(std::vector<uint32_t>& slots) {
  // From the highest slot down, each is filled with the last link (or dropped when it is the
  // last itself): deterministic, and no link moves but those that fill a slot.
  std::sort(slots.begin(), slots.end());
  for (auto it = slots.rbegin(); it != slots.rend(); ++it) {
    const uint32_t last = uint32_t(links.size() - 1);
    if (*it != last) setLink(*it, {links[last], formFactorSlope(last)});
    links.pop_back();
    if (hierarchy.hasSlopes()) formFactorSlopes.pop_back();
  }
}

void SolveState::addBytes(HierarchyBytes& bytes) const {
  hierarchy.addBytes(bytes);
  bytes.links += links.size() * sizeof(Link);
  bytes.linkSlopes += formFactorSlopes.size() * sizeof(float);
  bytes.radiositySpreads += radiositySpread.size() * sizeof(float);
  bytes.overlays += overlayCover.bytes();
  bytes.clusterState += clusterReflectance.size() * sizeof(double) + clusterMaySend.size();
}

}  // namespace strad

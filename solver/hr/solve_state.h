// What the passes of a hierarchical solve share (hr/hierarchical_solver.h): the hierarchy and
// its links, which refinement (hr/refiner.h) makes and the linear solve (hr/linear_solve.h)
// solves, and what both read of the scene and the settings. Both hold it by reference; what
// only one of them uses is its own.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/hr/hierarchy.h"
#include "solver/hr/link.h"
#include "solver/hr/oracle.h"
#include "solver/hr/overlays.h"
#include "solver/hr/settings.h"

namespace strad {

struct SolveState {
  // `settings` resolved (resolveSettings): eps and minArea set; std::logic_error otherwise.
  SolveState(const Placement& placement, const Oracle& oracle, SolverSettings settings,
             FrameWindow window);

  const Scene& scene() const { return hierarchy.placement().scene(); }
  // The links and their slopes (under the linear basis) change together through these.
  void appendLink(const MadeLink& made);
  void setLink(uint32_t slot, const MadeLink& made);
  // Removes the links at `slots`, each filled with the last link from the highest down.
  void removeLinks(std::vector<uint32_t>& slots);
  float formFactorSlope(uint32_t link) const {
    return formFactorSlopes.empty() ? 0.0f : formFactorSlopes[link];
  }
  // What one more element and one more link hold (with their slopes under the linear basis).
  uint64_t bytesPerElement() const {
    return sizeof(Element) + (hierarchy.hasSlopes() ? sizeof(Rgb) : 0);
  }
  uint64_t bytesPerLink() const {
    return sizeof(Link) + (hierarchy.hasSlopes() ? sizeof(float) : 0);
  }
  // Adds the accounted bytes of the elements, links, spreads and overlay cover held now.
  void addBytes(HierarchyBytes& bytes) const;
  uint64_t bytes() const {
    HierarchyBytes b;
    addBytes(b);
    return b.total();
  }
  // The largest reflectance component of an element's face, or of a cluster's faces.
  double largestReflectance(uint32_t e) const {
    return hierarchy.isCluster(e) ? clusterReflectance[e - hierarchy.rootCount()]
                                  : maxComponent(reflectance[hierarchy.faceOf(e)]);
  }
  // Whether light can reach the element's receiver side (it reflects) and leave its sender
  // side (it emits or reflects).
  bool reflects(uint32_t e) const { return largestReflectance(e) > 0; }
  bool maySend(uint32_t e) const {
    return hierarchy.isCluster(e) ? clusterMaySend[e - hierarchy.rootCount()] != 0
                                  : reflects(e) || maxComponent(emission[hierarchy.faceOf(e)]) > 0;
  }

  const Oracle& oracle;
  SolverSettings settings;
  Hierarchy hierarchy;
  std::vector<Link> links;  // in the order refinement left them
  // Per link under the linear time basis (where the hierarchy has slopes), empty otherwise.
  std::vector<float> formFactorSlopes;
  std::vector<glm::dvec3> reflectance, emission;  // per face, from its material
  double maxReflectance = 0;                      // largest reflectance component of any face
  // Per cluster, what largestReflectance and maySend read, from its faces.
  std::vector<double> clusterReflectance;
  std::vector<uint8_t> clusterMaySend;
  // Per element, a bound on how far its descendants' radiosities stray from its own
  // (push-pull's by-product, which refinement reads).
  std::vector<float> radiositySpread;
  // Where the overlays relay their light: rebuilt by refinement, used by gather and push-pull.
  OverlayCover overlayCover;
};

}  // namespace strad

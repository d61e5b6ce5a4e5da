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
  // Accounted bytes of the elements, links, spreads and overlay cover held now.
  uint64_t bytes() const;

  const Oracle& oracle;
  SolverSettings settings;
  Hierarchy hierarchy;
  std::vector<Link> links;                        // in the order refinement left them
  std::vector<glm::dvec3> reflectance, emission;  // per face, from its material
  double maxReflectance = 0;                      // largest reflectance component of any face
  // Per element, a bound on how far its descendants' radiosities stray from its own
  // (push-pull's by-product, which refinement reads).
  std::vector<float> radiositySpread;
  // Where the overlays relay their light: rebuilt by refinement, used by gather and push-pull.
  OverlayCover overlayCover;
};

}  // namespace strad

// The radiosity at the points of an evaluation grid, estimated by Monte Carlo path tracing of
// the radiosity equation on the scene's faces at one frame: an answer that owes nothing to a
// hierarchy, a mesh or an oracle, whose standard error is known at every point and falls as
// 1 / sqrt(paths). What `strad reference --method path-tracing` writes, and what a
// hierarchical reference is cross-checked against (docs/accuracy.md).
#pragma once

#include <cstdint>
#include <vector>

#include "solver/accel/visibility.h"
#include "solver/analysis/evaluation_grid.h"

namespace strad {

struct PathTracingSettings {
  int pathsPerPoint = 4096;
  uint64_t seed = 1;
};

// One frame's estimates, one per grid point, and their standard errors (per channel).
struct PathTracedFrame {
  std::vector<Rgb> radiosity, standardError;
};

class GridPathTracer {
 public:
  // `visibility` (its placement's scene) and `grid` must outlive the tracer.
  GridPathTracer(const Visibility& visibility, const EvaluationGrid& grid);

  // B = E + rho H at every grid point at `frame`, H the irradiance over pi from every surface's
  // front: on each path, the emitters' direct light by next-event estimation (a point drawn on
  // an emitting face by its power, shadowed as the solver's visibility shadows), then a cosine-
  // distributed bounce to the first face the ray meets (nothing from a face's back), ended by
  // Russian roulette on its reflectance. Deterministic whatever the thread count: each point
  // draws from its own stream of (seed, point), the same at every frame.
  PathTracedFrame trace(int frame, const PathTracingSettings& settings) const;

 private:
  const Visibility* visibility_;
  const EvaluationGrid* grid_;
  std::vector<uint32_t> emitters_;  // the emitting faces
  std::vector<double> emitterCdf_;  // by emitted power, increasing to 1
};

}  // namespace strad

// A fixed set of points over every face, where two solutions of the same scene are compared
// (strad bench: the same grid for both modes, whatever their hierarchies; strad reference and
// sweep: a solution against a converged reference).
#pragma once

#include <vector>

#include "solver/analysis/radiosity_difference.h"
#include "solver/hr/hierarchy.h"
#include "solver/hr/solve_setup.h"

namespace strad {

struct GridPoint {
  uint32_t face;
  Vec2 uv;
  double weight;  // the area the point stands for, m^2
  bool emits;     // on a face whose material emits
};

class EvaluationGrid {
 public:
  // pointsPerSide^2 points per face, at the centres of a regular grid of its parameter
  // domain, each weighted by the area it stands for.
  EvaluationGrid(const Scene& scene, int pointsPerSide);

  // Points about `spacing` metres apart on every face (at least 2 per side), so that the
  // points are spread by area: a wall gets as many as its area needs, a small box face a few.
  // What an area-weighted RMS over the whole scene needs, where a fixed count per face leaves
  // the large faces, which hold most of the area, with a handful of points.
  static EvaluationGrid withSpacing(const Scene& scene, double spacing);
  // The number of points withSpacing(scene, spacing) makes, counted without making them (at
  // most 2^63): a tiny spacing makes more than memory holds.
  static uint64_t pointCount(const Scene& scene, double spacing);
  // Throws ResourceError (enforceMemoryCap) when the grid at `spacing`, with `valuesPerPoint`
  // radiosities (Rgb) per point held beside it (its samples, in every form kept), would reach
  // `capBytes`: before the grid is built.
  static void checkMemoryCap(const Scene& scene, double spacing, double valuesPerPoint,
                             uint64_t capBytes);

  const std::vector<GridPoint>& points() const { return points_; }

  // The leaf radiosity at every grid point at `frame`.
  std::vector<Rgb> sample(const Hierarchy& hierarchy, int frame) const;
  // The smooth reconstruction at every grid point (RadiosityLookup::smoothRadiosity, what
  // `strad render --smooth` shows).
  std::vector<Rgb> sampleSmooth(const Hierarchy& hierarchy, int frame) const;
  // An observer of a solve that appends sample() of every frame it answers to *samples, in
  // frame order: what relativeRms compares. The grid and *samples must outlive the solve.
  SolutionObserver sampler(std::vector<std::vector<Rgb>>* samples) const;

  // Per frame, sqrt(sum w |B - R|^2 / sum w |R|^2) over the grid points (|.| the RGB norm),
  // with its mean and maximum over frames; 0 when both are black. Emitters, whose radiosity
  // is mostly their own emission, dominate the norm: without them (includeEmitters false) the
  // figure speaks of the reflected light alone.
  RadiosityDifference relativeRms(const std::vector<std::vector<Rgb>>& reference,
                                  const std::vector<std::vector<Rgb>>& other,
                                  bool includeEmitters = true) const;

 private:
  EvaluationGrid() = default;
  // Adds a face's points on a regular nu x nv grid of its parameter domain.
  void addFace(const Scene& scene, uint32_t face, int nu, int nv);

  std::vector<GridPoint> points_;
};

}  // namespace strad

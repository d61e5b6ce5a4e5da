#include "solver/analysis/evaluation_grid.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>

#include "solver/analysis/radiosity_lookup.h"
#include "solver/util/error.h"
#include "solver/util/format.h"
#include "solver/util/memory_cap.h"

namespace strad {

namespace {

Polygon localPolygon(const Face& face) {
  Polygon local;
  local.count = face.vertexCount;
  for (int i = 0; i < face.vertexCount; ++i) local.vertices[i] = face.local[i];
  return local;
}

// A face's grid at a spacing: nu x nv points of its parameter domain, in double since a tiny
// spacing gives counts beyond any integer. u runs along the first edge; v along the last (quads)
// or the second (triangles, whose grid is one square grid clipped to u + v < 1, so both sides
// take the longer count).
struct FaceGrid {
  double nu, nv;
  bool triangle;
  // nu nv on a quad; on a triangle the n (n - 1) / 2 points with i + j + 1 < n.
  double points() const { return triangle ? nu * (nu - 1) / 2 : nu * nv; }
};

FaceGrid faceGrid(const Face& face, double spacing) {
  static constexpr double kMinPerSide = 2;
  const auto perSide = [spacing](double length) {
    return std::max(kMinPerSide, std::ceil(length / spacing));
  };
  const double u = glm::length(face.local[1] - face.local[0]);
  const double v = glm::length(face.local[face.vertexCount - 1] - face.local[0]);
  if (face.vertexCount == 4) return {perSide(u), perSide(v), false};
  return {perSide(std::max(u, v)), perSide(std::max(u, v)), true};
}

}  // namespace

EvaluationGrid::EvaluationGrid(const Scene& scene, int pointsPerSide) {
  for (uint32_t f = 0; f < scene.faces.size(); ++f) addFace(scene, f, pointsPerSide, pointsPerSide);
}

EvaluationGrid EvaluationGrid::withSpacing(const Scene& scene, double spacing) {
  if (!(spacing > 0)) throw std::invalid_argument("grid spacing must be > 0");
  // Past int's counts per side, which no memory would hold anyway.
  if (pointCount(scene, spacing) > uint64_t(INT_MAX))
    throw ResourceError("an evaluation grid of more than 2^31 points, at spacing " +
                        formatNumber(spacing) + " m");
  EvaluationGrid grid;
  for (uint32_t f = 0; f < scene.faces.size(); ++f) {
    const FaceGrid face = faceGrid(scene.faces[f], spacing);
    grid.addFace(scene, f, int(face.nu), int(face.nv));
  }
  return grid;
}

uint64_t EvaluationGrid::pointCount(const Scene& scene, double spacing) {
  double points = 0;  // exact below 2^53
  for (const Face& face : scene.faces) points += faceGrid(face, spacing).points();
  return points < 0x1p63 ? uint64_t(points) : uint64_t(1) << 63;
}

void EvaluationGrid::checkMemoryCap(const Scene& scene, double spacing, double valuesPerPoint,
                                    uint64_t capBytes) {
  const uint64_t points = pointCount(scene, spacing);
  const double bytes = double(points) * (sizeof(GridPoint) + valuesPerPoint * sizeof(Rgb));
  enforceMemoryCap(capBytes, bytes < 0x1p63 ? uint64_t(bytes) : uint64_t(1) << 63,
                   "the evaluation grid of " + std::to_string(points) + " points at spacing " +
                       formatNumber(spacing) + " m and its samples (estimated)");
}

void EvaluationGrid::addFace(const Scene& scene, uint32_t f, int nu, int nv) {
  const Face& face = scene.faces[f];
  const double area = localPolygon(face).area();
  std::vector<Vec2> uvs;
  // On triangles (barycentric parameters, nu = nv) only the grid points inside count, those
  // with (i + 0.5) / nu + (j + 0.5) / nu < 1: in integers, as pointCount counts them.
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
      if (face.vertexCount == 4 || i + j + 1 < nu) uvs.emplace_back((i + 0.5) / nu, (j + 0.5) / nv);
  // Equal weights: the bilinear map of a planar quad is close to area-uniform, and the
  // points inside a triangle cover it evenly.
  const bool emits = scene.materialOf(f).emits();
  for (const Vec2& uv : uvs) points_.push_back({f, uv, area / double(uvs.size()), emits});
}

std::vector<Rgb> EvaluationGrid::sample(const Hierarchy& hierarchy, int frame) const {
  const RadiosityLookup lookup(hierarchy);
  std::vector<Rgb> values;
  values.reserve(points_.size());
  for (const GridPoint& p : points_) values.push_back(lookup.radiosity(p.face, p.uv, frame));
  return values;
}

std::vector<Rgb> EvaluationGrid::sampleSmooth(const Hierarchy& hierarchy, int frame) const {
  const RadiosityLookup lookup(hierarchy);
  std::vector<Rgb> values;
  values.reserve(points_.size());
  for (const GridPoint& p : points_) values.push_back(lookup.smoothRadiosity(p.face, p.uv, frame));
  return values;
}

SolutionObserver EvaluationGrid::sampler(std::vector<std::vector<Rgb>>* samples) const {
  return [this, samples](const HierarchicalSolver& solver, FrameWindow window) {
    for (int k = window.begin; k < window.end; ++k)
      samples->push_back(sample(solver.hierarchy(), k));
  };
}

RadiosityDifference EvaluationGrid::relativeRms(const std::vector<std::vector<Rgb>>& reference,
                                                const std::vector<std::vector<Rgb>>& other,
                                                bool includeEmitters) const {
  if (reference.size() != other.size())
    throw std::invalid_argument("grid samples of different frame counts");
  std::vector<double> perFrame;
  for (size_t k = 0; k < reference.size(); ++k) {
    if (reference[k].size() != points_.size() || other[k].size() != points_.size())
      throw std::invalid_argument("grid samples of another grid");
    RelativeRms rms;
    for (size_t i = 0; i < points_.size(); ++i)
      if (includeEmitters || !points_[i].emits)
        rms.add(points_[i].weight, reference[k][i], other[k][i]);
    perFrame.push_back(rms.value());
  }
  return RadiosityDifference::of(std::move(perFrame));
}

}  // namespace strad

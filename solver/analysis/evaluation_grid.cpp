#include "solver/analysis/evaluation_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/analysis/radiosity_lookup.h"

namespace strad {

namespace {

Polygon localPolygon(const Face& face) {
  Polygon local;
  local.count = face.vertexCount;
  for (int i = 0; i < face.vertexCount; ++i) local.vertices[i] = face.local[i];
  return local;
}

}  // namespace

EvaluationGrid::EvaluationGrid(const Scene& scene, int pointsPerSide) {
  for (uint32_t f = 0; f < scene.faces.size(); ++f) addFace(scene, f, pointsPerSide, pointsPerSide);
}

EvaluationGrid EvaluationGrid::withSpacing(const Scene& scene, double spacing) {
  if (!(spacing > 0)) throw std::invalid_argument("grid spacing must be > 0");
  static constexpr int kMinPerSide = 2;
  const auto perSide = [spacing](double length) {
    return std::max(kMinPerSide, int(std::ceil(length / spacing)));
  };
  EvaluationGrid grid;
  for (uint32_t f = 0; f < scene.faces.size(); ++f) {
    const Face& face = scene.faces[f];
    // u runs along the first edge; v along the last (quads) or the second (triangles, whose
    // grid is one square grid clipped to u + v < 1, so both sides take the longer count).
    const double u = glm::length(face.local[1] - face.local[0]);
    const double v = glm::length(face.local[face.vertexCount - 1] - face.local[0]);
    if (face.vertexCount == 4)
      grid.addFace(scene, f, perSide(u), perSide(v));
    else
      grid.addFace(scene, f, perSide(std::max(u, v)), perSide(std::max(u, v)));
  }
  return grid;
}

void EvaluationGrid::addFace(const Scene& scene, uint32_t f, int nu, int nv) {
  const Face& face = scene.faces[f];
  const double area = localPolygon(face).area();
  std::vector<Vec2> uvs;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const Vec2 uv((i + 0.5) / nu, (j + 0.5) / nv);
      // On triangles (barycentric parameters) only the grid points inside count.
      if (face.vertexCount == 4 || uv.x + uv.y < 1.0) uvs.push_back(uv);
    }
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

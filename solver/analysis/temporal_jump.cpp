#include "solver/analysis/temporal_jump.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/analysis/radiosity_lookup.h"

namespace strad {

TemporalJumps::TemporalJumps(const EvaluationGrid& grid, std::vector<int> referenceFrames)
    : grid_(&grid),
      frames_(std::move(referenceFrames)),
      largest_(frames_.size(), std::vector<double>(grid.points().size(), 0.0)) {}

int TemporalJumps::windowOf(int m) const {
  // The last reference frame k_r < m.
  const auto after = std::lower_bound(frames_.begin(), frames_.end(), m);
  return int(after - frames_.begin()) - 1;
}

void TemporalJumps::note(int m, size_t point, const glm::dvec3& jump) {
  const int r = windowOf(m);
  if (r < 0) return;
  double& largest = largest_[size_t(r)][point];
  largest = std::max(largest, glm::length(jump));
}

void TemporalJumps::observe(const Hierarchy& hierarchy, FrameWindow window) {
  const std::vector<GridPoint>& points = grid_->points();
  std::vector<Rgb> first;
  if (lastFrame_ >= 0 && lastFrame_ == window.begin - 1) {
    first = grid_->sample(hierarchy, window.begin);
    for (size_t i = 0; i < points.size(); ++i)
      note(window.begin, i, glm::dvec3(first[i]) - glm::dvec3(last_[i]));
  }
  const RadiosityLookup lookup(hierarchy);
  for (int m = window.begin + 1; m < window.end; ++m)
    for (size_t i = 0; i < points.size(); ++i) {
      const uint32_t before = lookup.leafAt(points[i].face, points[i].uv, m - 1).element;
      const uint32_t after = lookup.leafAt(points[i].face, points[i].uv, m).element;
      if (before != after)
        note(m, i, hierarchy.lineAt(after, m - 0.5) - hierarchy.lineAt(before, m - 0.5));
    }
  last_ = window.count() == 1 && !first.empty() ? std::move(first)
                                                : grid_->sample(hierarchy, window.end - 1);
  lastFrame_ = window.end - 1;
}

RadiosityDifference TemporalJumps::relativeTo(
    const std::vector<std::vector<Rgb>>& reference) const {
  if (reference.size() != frames_.size())
    throw std::invalid_argument("a reference of other frames than the jumps'");
  const std::vector<GridPoint>& points = grid_->points();
  std::vector<double> perFrame;
  for (size_t r = 0; r < frames_.size(); ++r) {
    double jump = 0, norm = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      if (points[i].emits) continue;
      const glm::dvec3 value(reference[r][i]);
      jump += points[i].weight * largest_[r][i] * largest_[r][i];
      norm += points[i].weight * glm::dot(value, value);
    }
    // Against a black reference, as RelativeRms: any jump is all error.
    perFrame.push_back(norm > 0 ? std::sqrt(jump / norm) : jump > 0 ? 1.0 : 0.0);
  }
  return RadiosityDifference::of(std::move(perFrame));
}

}  // namespace strad

#include "solver/analysis/reference_error.h"

#include <cmath>
#include <stdexcept>

namespace strad {

namespace {

double squaredNorm(const glm::dvec3& v) {
  return glm::dot(v, v);
}

}  // namespace

double flicker(const EvaluationGrid& grid, const std::vector<std::vector<Rgb>>& reference,
               const std::vector<std::vector<Rgb>>& solution) {
  const std::vector<GridPoint>& points = grid.points();
  if (solution.size() != reference.size())
    throw std::invalid_argument("grid samples of different frame counts");
  for (size_t j = 0; j < reference.size(); ++j)
    if (reference[j].size() != points.size() || solution[j].size() != points.size())
      throw std::invalid_argument("grid samples of another grid");
  double sumOfSquares = 0;
  size_t pairs = 0;
  for (size_t j = 0; j + 1 < reference.size(); ++j) {
    double difference = 0, norm = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      if (points[i].emits) continue;
      const glm::dvec3 r0(reference[j][i]), r1(reference[j + 1][i]);
      const glm::dvec3 change = glm::dvec3(solution[j + 1][i]) - glm::dvec3(solution[j][i]);
      difference += points[i].weight * squaredNorm(change - (r1 - r0));
      norm += points[i].weight * (squaredNorm(r0) + squaredNorm(r1)) / 2;
    }
    // Against a black reference at both frames, as RelativeRms: any change is all error.
    sumOfSquares += norm > 0 ? difference / norm : difference > 0 ? 1.0 : 0.0;
    ++pairs;
  }
  return pairs ? std::sqrt(sumOfSquares / double(pairs)) : 0.0;
}

ReferenceError errorAgainstReference(const EvaluationGrid& grid, const GridFrames& reference,
                                     const GridFrames& solution) {
  if (solution.frames != reference.frames)
    throw std::invalid_argument("the solution is not sampled at the reference's frames");
  ReferenceError result;
  result.error = grid.relativeRms(reference.radiosity, solution.radiosity, false);
  result.smoothError = grid.relativeRms(reference.smooth, solution.smooth, false);
  result.flicker = flicker(grid, reference.radiosity, solution.radiosity);
  return result;
}

}  // namespace strad

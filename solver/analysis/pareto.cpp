#include "solver/analysis/pareto.h"

#include <algorithm>
#include <cmath>

namespace strad {

std::vector<TradePoint> paretoFront(std::vector<TradePoint> points) {
  std::stable_sort(points.begin(), points.end(), [](const TradePoint& a, const TradePoint& b) {
    return a.seconds != b.seconds ? a.seconds < b.seconds : a.error < b.error;
  });
  std::vector<TradePoint> front;
  for (const TradePoint& p : points)
    if (front.empty() || p.error < front.back().error) front.push_back(p);
  return front;
}

std::optional<double> secondsToReach(const std::vector<TradePoint>& front, double error) {
  if (front.empty() || error > front.front().error || error < front.back().error)
    return std::nullopt;
  for (size_t i = 0; i < front.size(); ++i) {
    const TradePoint& slower = front[i];
    if (slower.error > error) continue;
    if (slower.error == error || i == 0) return slower.seconds;
    const TradePoint& faster = front[i - 1];
    if (slower.error == 0) return slower.seconds;
    const double t = (std::log(error) - std::log(faster.error)) /
                     (std::log(slower.error) - std::log(faster.error));
    return std::exp(std::log(faster.seconds) +
                    t * (std::log(slower.seconds) - std::log(faster.seconds)));
  }
  return std::nullopt;
}

std::optional<double> secondsAtMost(const std::vector<TradePoint>& front, double error) {
  if (front.empty() || !(front.front().error < error)) return std::nullopt;
  return front.front().seconds;
}

namespace {

std::optional<double> ratio(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a || !b || !(*b > 0)) return std::nullopt;
  return *a / *b;
}

}  // namespace

std::optional<double> EqualErrorSpeedup::speedup() const {
  return ratio(baselineSeconds, candidateSeconds);
}

std::optional<double> EqualErrorSpeedup::speedupAtLeast() const {
  return ratio(baselineSeconds, candidateAtMost);
}

std::optional<double> EqualErrorSpeedup::speedupAtMost() const {
  return ratio(baselineAtMost, candidateSeconds);
}

EqualErrorSpeedup equalErrorSpeedup(const std::vector<TradePoint>& baselineFront,
                                    const std::vector<TradePoint>& candidateFront, double error) {
  // A front either reaches the error or lies wholly below it, never both: one candidate's
  // result is the fastest of one.
  return equalErrorSpeedup(baselineFront, std::vector<std::vector<TradePoint>>{candidateFront},
                           error);
}

EqualErrorSpeedup equalErrorSpeedup(const std::vector<TradePoint>& baselineFront,
                                    const std::vector<std::vector<TradePoint>>& candidateFronts,
                                    double error) {
  EqualErrorSpeedup best{error,        secondsToReach(baselineFront, error),
                         std::nullopt, secondsAtMost(baselineFront, error),
                         std::nullopt, std::nullopt};
  std::optional<size_t> reaching, bounding;
  for (size_t i = 0; i < candidateFronts.size(); ++i) {
    if (const auto t = secondsToReach(candidateFronts[i], error);
        t && (!best.candidateSeconds || *t < *best.candidateSeconds))
      best.candidateSeconds = t, reaching = i;
    if (const auto t = secondsAtMost(candidateFronts[i], error);
        t && (!best.candidateAtMost || *t < *best.candidateAtMost))
      best.candidateAtMost = t, bounding = i;
  }
  // A bound is quoted only where no candidate reaches the error, as for a single front.
  if (best.candidateSeconds) best.candidateAtMost.reset();
  best.candidate = best.candidateSeconds ? reaching : bounding;
  return best;
}

}  // namespace strad

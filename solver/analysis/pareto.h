// The speed/accuracy trade of a set of runs: the Pareto front of time against error, and the
// time a front needs to reach a given error, interpolated log-log between its runs (time and
// error both follow roughly power laws of the refinement threshold, so straight lines in
// log-log are the natural interpolant).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace strad {

struct TradePoint {
  double seconds = 0;
  double error = 0;
  size_t run = 0;  // the run's index in whatever list the points came from
};

// The points no other point beats: none is both as fast and as accurate, and better in one.
// Sorted by increasing time, so the errors strictly decrease. Ties (same time and error) keep
// the first run.
std::vector<TradePoint> paretoFront(std::vector<TradePoint> points);

// The time `front` (from paretoFront) needs to reach `error`: a run's own time when its error
// equals it, else the log-log interpolation between the two runs that bracket it. Nothing
// when the front does not bracket it (every run is worse, or every run is better: how much
// faster a coarser run would be is not measured). A run with error 0 reaches every error at its
// own time.
std::optional<double> secondsToReach(const std::vector<TradePoint>& front, double error);

// Where every run of `front` is better than `error`: its fastest run's time, a bound on the time
// the front needs to reach `error` (a coarser run would be faster, by how much is unmeasured).
// Nothing otherwise.
std::optional<double> secondsAtMost(const std::vector<TradePoint>& front, double error);

// Two modes' times to reach one error, and their ratio, where both fronts bracket it; where a
// front lies wholly below the error, the bound on its time instead, and on the ratio.
struct EqualErrorSpeedup {
  double error = 0;
  std::optional<double> baselineSeconds, candidateSeconds;
  std::optional<double> baselineAtMost, candidateAtMost;  // secondsAtMost
  // Against several candidate fronts: the index of the one that gave candidateSeconds (or,
  // where none reaches the error, candidateAtMost).
  std::optional<size_t> candidate;
  // baseline / candidate, when both are known.
  std::optional<double> speedup() const;
  // baseline / candidate's bound, when the one is known and the other bounded.
  std::optional<double> speedupAtLeast() const;
  // baseline's bound / candidate, likewise.
  std::optional<double> speedupAtMost() const;
};

EqualErrorSpeedup equalErrorSpeedup(const std::vector<TradePoint>& baselineFront,
                                    const std::vector<TradePoint>& candidateFront, double error);

// The same against the fastest of several candidates (oracles), each read off its own front:
// the least time of those that reach the error; when none does, the least bound. The front of
// all their runs together is not used, because interpolating between runs of two candidates
// claims a trade that neither measured, and can fall below the faster candidate's own.
EqualErrorSpeedup equalErrorSpeedup(const std::vector<TradePoint>& baselineFront,
                                    const std::vector<std::vector<TradePoint>>& candidateFronts,
                                    double error);

}  // namespace strad

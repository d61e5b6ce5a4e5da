// Pareto fronts and the log-log interpolation of time against error, on synthetic curves whose
// answers are known in closed form.
#include "solver/analysis/pareto.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace strad;

namespace {

// Runs on the power law t = a e^-b at the given errors.
std::vector<TradePoint> powerLaw(double a, double b, const std::vector<double>& errors) {
  std::vector<TradePoint> points;
  for (size_t i = 0; i < errors.size(); ++i)
    points.push_back({a * std::pow(errors[i], -b), errors[i], i});
  return points;
}

}  // namespace

TEST_CASE("the front keeps the runs nobody beats, fastest first", "[pareto]") {
  const std::vector<TradePoint> points = {{10, 0.05, 0}, {1, 0.20, 1},
                                          {5, 0.30, 2},  // 2: slower and worse than 1
                                          {3, 0.10, 3},  {3, 0.12, 4},  // 4: as fast as 3, worse
                                          {20, 0.05, 5},  // 5: slower than 0 at the same error
                                          {30, 0.01, 6}};
  const std::vector<TradePoint> front = paretoFront(points);
  REQUIRE(front.size() == 4);
  CHECK(front[0].run == 1);
  CHECK(front[1].run == 3);
  CHECK(front[2].run == 0);
  CHECK(front[3].run == 6);
  for (size_t i = 1; i < front.size(); ++i) {
    CHECK(front[i].seconds > front[i - 1].seconds);
    CHECK(front[i].error < front[i - 1].error);
  }
  CHECK(paretoFront({}).empty());
}

TEST_CASE("log-log interpolation is exact on a power law", "[pareto]") {
  const std::vector<TradePoint> front = paretoFront(powerLaw(2.0, 1.5, {0.2, 0.1, 0.04, 0.01}));
  for (double e : {0.2, 0.15, 0.1, 0.05, 0.02, 0.01}) {
    const auto t = secondsToReach(front, e);
    REQUIRE(t);
    CHECK(*t == Approx(2.0 * std::pow(e, -1.5)));
  }
  // Outside the measured range: not extrapolated.
  CHECK_FALSE(secondsToReach(front, 0.005));
  CHECK_FALSE(secondsToReach(front, 0.3));
  CHECK_FALSE(secondsToReach({}, 0.1));
}

TEST_CASE("a run with no error reaches every error below the next run's", "[pareto]") {
  const std::vector<TradePoint> front = paretoFront({{1, 0.1, 0}, {4, 0.0, 1}});
  CHECK(secondsToReach(front, 0.05) == Approx(4));
  CHECK(secondsToReach(front, 0.0) == Approx(4));
  CHECK(secondsToReach(front, 0.1) == Approx(1));
}

TEST_CASE("the equal-error speedup of two power laws is their ratio", "[pareto]") {
  // Baseline t = 8 e^-1, candidate t = 1 e^-1: 8x at every error both reach.
  const auto baseline = paretoFront(powerLaw(8, 1, {0.2, 0.05, 0.02}));
  const auto candidate = paretoFront(powerLaw(1, 1, {0.3, 0.1, 0.04}));
  const EqualErrorSpeedup at = equalErrorSpeedup(baseline, candidate, 0.08);
  REQUIRE(at.speedup());
  CHECK(*at.speedup() == Approx(8));
  CHECK(*at.baselineSeconds == Approx(100));
  // 0.03 is out of the candidate's range: no ratio, the baseline's time still known.
  const EqualErrorSpeedup out = equalErrorSpeedup(baseline, candidate, 0.03);
  CHECK(out.baselineSeconds);
  CHECK_FALSE(out.candidateSeconds);
  CHECK_FALSE(out.speedup());
}

TEST_CASE("a front wholly below an error bounds its time there by its fastest run", "[pareto]") {
  // Baseline t = 8 e^-1, candidate t = 1 e^-1: the true ratio is 8 at every error.
  const auto baseline = paretoFront(powerLaw(8, 1, {0.2, 0.05, 0.02}));
  const auto candidate = paretoFront(powerLaw(1, 1, {0.1, 0.04}));
  // At 0.15 every candidate run is better: it needs at most its fastest run's 10 s.
  const EqualErrorSpeedup below = equalErrorSpeedup(baseline, candidate, 0.15);
  CHECK_FALSE(below.speedup());
  REQUIRE(below.candidateAtMost);
  CHECK(*below.candidateAtMost == Approx(10));
  REQUIRE(below.speedupAtLeast());
  CHECK(*below.speedupAtLeast() == Approx(8 / 0.15 / 10));
  CHECK(*below.speedupAtLeast() <= 8);
  // At 0.25 every baseline run is better: the ratio is at most its fastest run's 40 s against
  // the 4 s of a candidate that reaches 0.25.
  const auto wider = paretoFront(powerLaw(1, 1, {0.3, 0.1, 0.04}));
  const EqualErrorSpeedup above = equalErrorSpeedup(baseline, wider, 0.25);
  CHECK(above.baselineAtMost == Approx(40));
  CHECK_FALSE(above.speedupAtLeast());
  REQUIRE(above.speedupAtMost());
  CHECK(*above.speedupAtMost() == Approx(10));
  CHECK(*above.speedupAtMost() >= 8);
  // A front worse than the error everywhere bounds nothing.
  CHECK_FALSE(equalErrorSpeedup(baseline, candidate, 0.03).candidateAtMost);
  CHECK_FALSE(secondsAtMost({}, 0.1));
}

TEST_CASE("against several candidates the fastest one at the error wins, on its own front",
          "[pareto]") {
  // Baseline t = 20 / e. Candidate a: t = 0.2 / e, 2 s at 10 %. Candidate b ran once near
  // there, at 2.1 s. The front of all their runs would put b's run at 10 % and claim 2.1 s.
  const auto baseline = paretoFront(powerLaw(20, 1, {0.2, 0.05, 0.01}));
  const auto a = paretoFront(powerLaw(0.2, 1, {0.2, 0.0125}));
  const std::vector<TradePoint> b = {{2.1, 0.1, 0}, {100, 0.001, 1}};
  const EqualErrorSpeedup at = equalErrorSpeedup(baseline, {a, b}, 0.1);
  REQUIRE(at.speedup());
  CHECK(*at.candidateSeconds == Approx(2));
  CHECK(*at.speedup() == Approx(100));
  CHECK_FALSE(at.candidateAtMost);
  CHECK(at.candidate == 0u);
  // Where only b reaches the error, b's time; where none does, the least bound.
  const EqualErrorSpeedup fine = equalErrorSpeedup(baseline, {a, b}, 0.005);
  CHECK(*fine.candidateSeconds == Approx(*secondsToReach(b, 0.005)));
  CHECK(fine.candidate == 1u);
  const EqualErrorSpeedup below = equalErrorSpeedup(baseline, {a, b}, 0.3);
  CHECK_FALSE(below.candidateSeconds);
  CHECK(below.candidateAtMost == Approx(1));
  // No candidate: the baseline's side alone.
  const EqualErrorSpeedup none =
      equalErrorSpeedup(baseline, std::vector<std::vector<TradePoint>>{}, 0.1);
  CHECK(*none.baselineSeconds == Approx(200));
  CHECK_FALSE(none.speedup());
}

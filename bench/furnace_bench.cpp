// The closed furnaces at the defaults, in both modes, one thread: what a solve costs as the
// reflectance nears 1, where a link threshold proportional to (1 - rho) would refine every face
// to the smallest elements. The counters hold the cost (elements, links, accounted bytes) and
// the largest departure of any face at any frame from the exact E / (1 - rho).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "baseline/solve.h"
#include "bench/bench_scenes.h"
#include "solver/util/parallel.h"

namespace strad {
namespace {

// The largest |B / exact - 1| over the objects, frames and channels of `solution`.
double largestDeparture(const Solution& solution, double exact) {
  double largest = 0;
  for (const ObjectRadiosity& object : solution.objects)
    for (const Rgb& b : object.perFrame)
      for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(double(b[c]) / exact - 1));
  return largest;
}

void BM_Furnace(benchmark::State& state, const std::string& file, Mode mode, double exact) {
  const ThreadLimit oneThread(1);
  const BenchScene& bench = benchScene(file);
  Solution solution;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    solution = solve(bench.setup, mode);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["elements"] = double(solution.counts.elements);
  state.counters["links"] = double(solution.counts.links);
  state.counters["hierarchy_bytes"] = double(solution.hierarchyBytes);
  state.counters["largest_departure"] = largestDeparture(solution, exact);
  state.SetLabel(bench.scene.name + " " + modeName(mode));
}

void furnaceArguments(benchmark::internal::Benchmark* b) {
  b->Iterations(1)->Repetitions(3)->UseManualTime()->Unit(benchmark::kMillisecond);
}

#define STRAD_FURNACE(name, rho)                                                                 \
  BENCHMARK_CAPTURE(BM_Furnace, name##_static, std::string("analytic/furnace-" #rho ".json"),    \
                    Mode::FrameByFrame, 1 / (1 - rho))                                           \
      ->Apply(furnaceArguments);                                                                 \
  BENCHMARK_CAPTURE(BM_Furnace, name##_spacetime, std::string("analytic/furnace-" #rho ".json"), \
                    Mode::SpaceTime, 1 / (1 - rho))                                              \
      ->Apply(furnaceArguments)

STRAD_FURNACE(furnace_0_5, 0.5);
STRAD_FURNACE(furnace_0_9, 0.9);
STRAD_FURNACE(furnace_0_99, 0.99);
STRAD_FURNACE(furnace_0_999, 0.999);

}  // namespace
}  // namespace strad

// The unit costs of the modelled work (solver/analysis/work_model.h): ACTOR solved at each
// mode's defaults on one thread (for frame by frame, one frame in 5, each solved alone as the
// baseline solves it; for space-time, the whole animation), each phase's time over the counts
// of the work it did. The constants in work_model.cpp are each mode's medians.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/bench_scenes.h"
#include "solver/hr/hierarchical_solver.h"
#include "solver/util/parallel.h"

namespace strad {
namespace {

void BM_UnitCosts(benchmark::State& state, Mode mode) {
  const ThreadLimit oneThread(1);
  const SolveSetup& setup = benchScene("actor.json").setup;
  std::vector<FrameWindow> windows;
  if (mode == Mode::SpaceTime)
    windows.push_back({0, setup.frames()});
  else
    for (int k = 0; k < setup.frames(); k += 5) windows.push_back({k, k + 1});
  PhaseTimes timing;
  Counts counts;
  for (auto _ : state) {
    timing = {};
    counts = {};
    for (const FrameWindow& window : windows) {
      HierarchicalSolver solver(setup.placement(), setup.oracle(), setup.settings(mode), window);
      solver.solve();
      timing += solver.timing();
      counts += solver.counts();
    }
  }
  state.counters["ray_s"] = timing.visibility_s / double(counts.rays);
  state.counters["form_factor_s"] =
      (timing.formFactor_s + timing.refineOverhead_s) / double(counts.formFactors);
  state.counters["gathered_link_s"] =
      (timing.gather_s + timing.pushPull_s) / double(counts.gatheredLinks);
  // How much of the solve the three phases explain (the rest: initial linking, set-up).
  state.counters["explained"] = (timing.visibility_s + timing.formFactor_s +
                                 timing.refineOverhead_s + timing.gather_s + timing.pushPull_s) /
                                timing.total_s;
}

BENCHMARK_CAPTURE(BM_UnitCosts, actor_static, Mode::FrameByFrame)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_UnitCosts, actor_spacetime, Mode::SpaceTime)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace strad

// The unit costs of the modelled work (solver/analysis/work_model.h): ACTOR solved at each
// mode's defaults on one thread (frame 37 alone for frame by frame, the whole animation for
// space-time), each phase's time over the counts of the work it did. The constants in
// work_model.h are the mean of the two modes' medians.
#include <benchmark/benchmark.h>

#include "bench/bench_scenes.h"
#include "solver/hr/hierarchical_solver.h"
#include "solver/util/parallel.h"

namespace strad {
namespace {

void BM_UnitCosts(benchmark::State& state, Mode mode) {
  const ThreadLimit oneThread(1);
  const SolveSetup& setup = benchScene("actor.json").setup;
  const FrameWindow window =
      mode == Mode::SpaceTime ? FrameWindow{0, setup.frames()} : FrameWindow{37, 38};
  PhaseTimes timing;
  Counts counts;
  for (auto _ : state) {
    HierarchicalSolver solver(setup.placement(), setup.oracle(), setup.settings(mode), window);
    solver.solve();
    timing = solver.timing();
    counts = solver.counts();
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

// The kernels of an iteration in both modes, on ACTOR and LIGHT at the default settings and one
// thread: the link estimate that refinement runs for every new link (form factor and
// visibility samples), gather and push-pull. Each runs on a hierarchy solved once, outside the
// timing: one frame (frame 37) for static mode, the whole animation for space-time.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "bench/bench_scenes.h"
#include "solver/hr/hierarchical_solver.h"
#include "solver/util/parallel.h"

namespace strad {
namespace {

HierarchicalSolver& solved(const std::string& file, bool spacetime) {
  static std::map<std::pair<std::string, bool>, std::unique_ptr<HierarchicalSolver>> solvers;
  auto& solver = solvers[{file, spacetime}];
  if (!solver) {
    const SolveSetup& setup = benchScene(file).setup;
    const FrameWindow window = spacetime ? FrameWindow{0, setup.frames()} : FrameWindow{37, 38};
    // Frame by frame's eps in both windows: the steps are timed on hierarchies refined alike.
    solver = std::make_unique<HierarchicalSolver>(setup.placement(), setup.oracle(),
                                                  setup.settings(Mode::FrameByFrame), window);
    solver->solve();
  }
  return *solver;
}

void BM_LinkEstimate(benchmark::State& state, const std::string& file, bool spacetime) {
  const ThreadLimit oneThread(1);
  const HierarchicalSolver& solver = solved(file, spacetime);
  const std::vector<Link>& links = solver.links();
  OracleWork work;
  size_t i = 0;
  for (auto _ : state) {
    // Every 97th link, so the sample spans the hierarchy's levels.
    const Link& l = links[i];
    benchmark::DoNotOptimize(
        benchScene(file).setup.oracle().estimate(solver.hierarchy(), l.receiver, l.sender, work));
    i = (i + 97) % links.size();
  }
  state.counters["estimates_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rays_per_estimate"] = double(work.rays) / double(state.iterations());
}

// Gather and push-pull only read the links and rewrite the radiosities they derive, so timing
// them on a converged solution leaves it as it was.
void BM_GatherAndPushPull(benchmark::State& state, const std::string& file, bool spacetime) {
  const ThreadLimit oneThread(1);
  HierarchicalSolver& solver = solved(file, spacetime);
  for (auto _ : state) {
    solver.gather();
    benchmark::DoNotOptimize(solver.pushPull());
  }
  state.counters["links"] = double(solver.links().size());
  state.counters["links_per_s"] = benchmark::Counter(
      double(solver.links().size()) * double(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_LinkEstimate, actor_static, "actor.json", false);
BENCHMARK_CAPTURE(BM_LinkEstimate, actor_spacetime, "actor.json", true);
BENCHMARK_CAPTURE(BM_LinkEstimate, light_static, "light.json", false);
BENCHMARK_CAPTURE(BM_LinkEstimate, light_spacetime, "light.json", true);
BENCHMARK_CAPTURE(BM_GatherAndPushPull, actor_static, "actor.json", false);
BENCHMARK_CAPTURE(BM_GatherAndPushPull, actor_spacetime, "actor.json", true);
BENCHMARK_CAPTURE(BM_GatherAndPushPull, light_static, "light.json", false);
BENCHMARK_CAPTURE(BM_GatherAndPushPull, light_spacetime, "light.json", true);

}  // namespace
}  // namespace strad

// One static frame of ACTOR and LIGHT solved as the frame-by-frame baseline solves it: a
// HierarchicalSolver over the one-frame window, default settings, one thread. The time is that
// of building the solver (initial links) and solving; loading the scene, placing it and
// building the visibility structure happen once, outside, as in solveFrameByFrame. The argument
// is the frame: 0, and 37, the middle of the built-in scenes' 75.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "baseline/frame_by_frame.h"
#include "bench/bench_scenes.h"
#include "solver/util/parallel.h"

namespace strad {
namespace {

void BM_StaticFrame(benchmark::State& state, const std::string& file) {
  const ThreadLimit oneThread(1);
  const BenchScene& bench = benchScene(file);
  const int frame = int(state.range(0));
  if (frame >= bench.setup.frames()) {
    state.SkipWithError("the scene has fewer frames");
    return;
  }
  Counts counts;
  uint64_t hierarchyBytes = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto solver = solveOneFrame(bench.setup, frame);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(elapsed);
    seconds += elapsed;
    counts = solver->counts();
    hierarchyBytes = solver->peakBytes();
  }
  state.counters["elements"] = double(counts.elements);
  state.counters["links"] = double(counts.links);
  state.counters["rays"] = double(counts.rays);
  state.counters["iterations"] = double(counts.iterations);
  state.counters["hierarchy_bytes"] = double(hierarchyBytes);
  // Over the solve's wall time: kIsRate would divide by the loop's CPU time instead.
  state.counters["rays_per_s"] = double(counts.rays) * double(state.iterations()) / seconds;
  // Links made per second of the solve: the figure SPLASH-2's HR is compared on.
  state.counters["links_per_s"] = double(counts.links) * double(state.iterations()) / seconds;
  state.SetLabel(bench.scene.name + " frame " + std::to_string(frame) + " of " +
                 std::to_string(bench.setup.frames()));
}

// One solve a repetition, timed by hand: the built-in scenes' frames take about a second.
void frameArguments(benchmark::internal::Benchmark* b) {
  b->ArgName("frame")->Arg(0)->Arg(37)->Iterations(1)->Repetitions(5)->UseManualTime()->Unit(
      benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(BM_StaticFrame, actor, std::string("actor.json"))->Apply(frameArguments);
BENCHMARK_CAPTURE(BM_StaticFrame, light, std::string("light.json"))->Apply(frameArguments);

}  // namespace
}  // namespace strad

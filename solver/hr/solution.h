// What a solve produces, in either mode: the per-object radiosity at every frame, and the
// measurements that go into a report (SPEC section 3).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "solver/hr/hierarchy_bytes.h"
#include "solver/hr/settings.h"
#include "solver/scene/frame_window.h"
#include "solver/util/geometry.h"

namespace strad {

// Where a solve is, for a progress display: the frames being solved (one at a time in static
// mode, all at once in space-time mode) of the animation's, the refinement pass and the links
// made so far, and the iterations with their convergence measure.
struct ProgressReport {
  int frameBegin = 0, frameEnd = 0, frames = 0;
  uint64_t pass = 0, links = 0;
  uint64_t iteration = 0;
  double change = 0;  // the last step's largest change, relative to the largest radiosity
  double target = 0;  // the change below which the solve has converged, relative
};
using Progress = std::function<void(const ProgressReport&)>;

struct PhaseTimes {
  // Wall-clock seconds of the phases; refine_s includes the initial links and the estimates of
  // every link made.
  double refine_s = 0, gather_s = 0, pushPull_s = 0, total_s = 0;
  // Thread-seconds inside visibility and form factors: tick counts summed over the worker
  // threads, so with T threads up to T times the wall time those parts of refinement take.
  double visibility_s = 0, formFactor_s = 0;
  // Refinement outside visibility and form factors, in wall-clock seconds:
  // refine_s - (visibility_s + formFactor_s) / T, T the worker threads the solve had. Of the
  // T x refine_s thread-seconds refinement had, what visibility and form factors did not use
  // went to the rest of refinement or to threads idle beside a serial part: per thread, the
  // wall time that costs (exact at one thread). Not a timed interval, since visibility and
  // form factors run interleaved with the rest of every estimate; not from single-threaded
  // runs only, since the workflow's benches use two threads.
  double refineOverhead_s = 0;
  // The solve up to the end of its second iteration, when the emitters' light has been
  // gathered once: what the same solve stopped there (--max-iterations 2) takes, but for the
  // hierarchy's teardown. Inside total_s, with the build as total_s has it; the rest of
  // total_s is the indirect light's (reports/paper.md, section 5).
  double direct_s = 0;
  PhaseTimes& operator+=(const PhaseTimes& o);
};

// Calls visit(key, t.member...) for each member of one or more PhaseTimes, by its report key
// (SPEC section 3): the one list of them that reports, sums and comparisons go through.
template <typename Visit, typename... T>
void forEachField(Visit&& visit,
                  T&... t) requires(std::is_same_v<std::remove_const_t<T>, PhaseTimes>&&...) {
  visit("total_s", t.total_s...);
  visit("refine_s", t.refine_s...);
  visit("visibility_s", t.visibility_s...);
  visit("form_factor_s", t.formFactor_s...);
  visit("refine_overhead_s", t.refineOverhead_s...);
  visit("gather_s", t.gather_s...);
  visit("push_pull_s", t.pushPull_s...);
  visit("direct_s", t.direct_s...);
}

struct Counts {
  uint64_t elements = 0, links = 0, spaceSplits = 0, timeSplits = 0, pushdowns = 0;
  uint64_t overlaySplits = 0;  // groups of four overlays made (hr/overlays.h)
  uint64_t rays = 0, formFactors = 0;
  uint64_t clearShafts = 0;    // visibility estimates no ray was needed for: nothing in the shaft
  uint64_t reusedSamples = 0;  // frame estimates the round before had made (hr/frame_sample_memo.h)
  uint64_t iterations = 0;     // steps of gather and push-pull (GMRES applies one a product)
  uint64_t gatheredLinks = 0;  // links gathered over, summed over the steps
  uint64_t refinePasses = 0;   // passes of refinement, each followed by solving
  uint64_t clusters = 0;       // elements of the cluster tree (hr/cluster_tree.h)
  uint64_t clusterLinks = 0;   // links with a cluster at one end or both, at the end
  Counts& operator+=(const Counts& o);
};

template <typename Visit, typename... C>
void forEachField(Visit&& visit,
                  C&... c) requires(std::is_same_v<std::remove_const_t<C>, Counts>&&...) {
  visit("elements", c.elements...);
  visit("links", c.links...);
  visit("space_splits", c.spaceSplits...);
  visit("time_splits", c.timeSplits...);
  visit("pushdowns", c.pushdowns...);
  visit("overlay_splits", c.overlaySplits...);
  visit("rays", c.rays...);
  visit("form_factors", c.formFactors...);
  visit("clear_shafts", c.clearShafts...);
  visit("reused_samples", c.reusedSamples...);
  visit("iterations", c.iterations...);
  visit("gathered_links", c.gatheredLinks...);
  visit("refine_passes", c.refinePasses...);
  visit("clusters", c.clusters...);
  visit("cluster_links", c.clusterLinks...);
}

struct ObjectRadiosity {
  std::string name;
  double area = 0;
  std::vector<Rgb> perFrame;  // area-weighted mean radiosity at each frame
};

struct Solution {
  Mode mode = Mode::FrameByFrame;
  int frames = 0;
  SolverSettings settings;
  PhaseTimes timing;
  Counts counts;  // summed over frames in static mode
  // Accounted bytes of elements and links (the peak over frames in static mode), and by kind at
  // that peak (their total).
  uint64_t hierarchyBytes = 0;
  HierarchyBytes hierarchyByKind;
  // The peak bytes of the per-frame estimates kept between refinement rounds
  // (hr/frame_sample_memo.h): time saved for memory, beside the hierarchy's. 0 frame by frame.
  uint64_t sampleMemoBytes = 0;
  // The visibility structures' bytes (WindowStructures::bytes): over every frame, which both
  // modes share, or the largest window's; 0 in a report from before it was recorded.
  uint64_t visibilityBytes = 0;
  uint64_t peakRssBytes = 0;
  std::string peakRssSource;  // where peakRssBytes was read (PeakRss::source)
  // Whether every solve converged before the iteration cap, and the largest last change
  // relative to the largest radiosity (of any frame in static mode).
  bool converged = true;
  double lastChange = 0;
  // Whether a solve stopped short of --tolerance because single precision storage could not
  // show a smaller change (HierarchicalSolver::precisionLimited); not converged then.
  bool precisionLimited = false;
  std::vector<ObjectRadiosity> objects;
  // The windows a space-time solve was solved in, where --max-memory made them other than its
  // settings' (frameWindows of window_frames): a window the cap stopped is solved again as two
  // halves. Empty otherwise, and frame by frame.
  std::vector<FrameWindow> cappedWindows;
  // Every run's total_s when the solve was repeated (`solve --repeat`), timing being the median
  // run's; empty for a single run.
  std::vector<double> repeatTotals_s;

  // Appends a frame: every object's mean radiosity at it, in the objects' order.
  void addFrame(const std::vector<Rgb>& radiosity);
};

class Placement;

// A solution with its mode, settings and objects (names and areas) filled in, no frames yet.
Solution emptySolution(Mode mode, const Placement& placement, const SolverSettings& settings);

}  // namespace strad

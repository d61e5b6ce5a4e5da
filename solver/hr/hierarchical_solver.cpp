#include "solver/hr/hierarchical_solver.h"

#include <algorithm>

#include "solver/util/memory_cap.h"
#include "solver/util/parallel.h"
#include "solver/util/timer.h"

namespace strad {

HierarchicalSolver::HierarchicalSolver(const Placement& placement, const Oracle& oracle,
                                       const SolverSettings& settings, FrameWindow window)
    : state_(placement, oracle, settings, window),
      refiner_(state_),
      linearSolve_(state_, timing_) {}

double HierarchicalSolver::largestRadiosity() const {
  double largest = 0;
  for (uint32_t f = 0; f < state_.hierarchy.rootCount(); ++f)
    largest = std::max(largest, double(maxAbs(state_.hierarchy[f].radiosity)));
  return largest;
}

uint64_t HierarchicalSolver::noteBytes(uint64_t scratch) {
  HierarchyBytes now = bytesByKind();
  now.solveScratch = scratch;
  const uint64_t total = now.total();
  if (total > peakBytes_.total()) peakBytes_ = now;
  return total;
}

HierarchyBytes HierarchicalSolver::bytesByKind() const {
  HierarchyBytes bytes;
  state_.addBytes(bytes);
  bytes.refinement = refiner_.bytes();
  bytes.gatherSums = linearSolve_.bytes();
  return bytes;
}

void HierarchicalSolver::noteChange(double change) {
  const double largest = largestRadiosity();
  lastChange_ = largest > 0 ? change / largest : 0.0;
  reportProgress();
}

void HierarchicalSolver::reportProgress() const {
  if (!progress_) return;
  ProgressReport report;
  report.pass = passes_;
  report.links = state_.links.size();
  report.iteration = linearSolve_.iterations();
  report.change = lastChange_;
  report.target = linearSolve_.changeTarget(1.0);
  progress_(report);
}

double HierarchicalSolver::converge() {
  // GMRES's vectors are checked against the memory cap with the hierarchy, before its basis is
  // allocated: at space-time's defaults they can outweigh the links.
  const auto scratch = [&](uint64_t bytes) {
    enforceMemoryCap(state_.settings.maxMemoryBytes, noteBytes(bytes),
                     "the hierarchy's elements and links with the linear solve's vectors");
  };
  return linearSolve_.converge(scratch, [&](double change) { noteChange(change); });
}

void HierarchicalSolver::solve(const Progress& progress) {
  progress_ = progress;
  const auto start = Clock::now();
  auto phase = Clock::now();
  refiner_.linkFaces();
  timing_.refine_s += secondsSince(phase);
  // Radiosities start at 0: the first step, with nothing gathered, sets B = E.
  noteChange(linearSolve_.jacobiStep());
  // Each pass refines the links that ask for it at the current radiosities, then solves: one
  // step while links are still being made, to convergence once a pass made none. A pass that
  // refines nothing at a converged solution ends the solve.
  bool solved = false, withinTolerance = false;
  while (linearSolve_.iterations() < uint64_t(state_.settings.maxIterations)) {
    phase = Clock::now();
    refiner_.beginPass(largestRadiosity());
    ++passes_;
    const uint64_t refined = refiner_.refine(linearSolve_.bytes(), [&] { reportProgress(); });
    timing_.refine_s += secondsSince(phase);
    noteBytes();
    if (refined == 0 && solved) {
      converged_ = withinTolerance;
      precisionLimited_ = !withinTolerance;
      break;
    }
    const double change = refined > 0 ? linearSolve_.jacobiStep() : converge();
    solved = change <= linearSolve_.changeTarget(largestRadiosity());
    withinTolerance = linearSolve_.withinTolerance(change, largestRadiosity());
    noteChange(change);
    if (passes_ == 1) timing_.direct_s = secondsSince(start);
  }
  refiner_.endSolve();
  const OracleWork& work = refiner_.work();
  timing_.visibility_s = double(work.visibilityTicks) * secondsPerTick();
  timing_.formFactor_s = double(work.formFactorTicks) * secondsPerTick();
  // PhaseTimes says why. The tick rate, measured over a millisecond, could take a near-zero
  // overhead below zero.
  timing_.refineOverhead_s = std::max(
      0.0, timing_.refine_s - (timing_.visibility_s + timing_.formFactor_s) / workerThreads());
  timing_.total_s = secondsSince(start);
  // With fewer than two iterations allowed, the solve is its direct light's.
  if (passes_ == 0) timing_.direct_s = timing_.total_s;
  progress_ = {};
}

Counts HierarchicalSolver::counts() const {
  Counts c = refiner_.counts();
  c.elements = state_.hierarchy.size();
  c.links = state_.links.size();
  c.iterations = linearSolve_.iterations();
  c.gatheredLinks = linearSolve_.gatheredLinks();
  c.refinePasses = passes_;
  const Hierarchy& h = state_.hierarchy;
  c.clusters = h.clusters().size();
  c.clusterLinks =
      uint64_t(std::count_if(state_.links.begin(), state_.links.end(), [&](const Link& l) {
        return h.isCluster(l.receiver) || h.isCluster(l.sender);
      }));
  return c;
}

std::vector<Rgb> HierarchicalSolver::objectRadiosity(int frame) const {
  const Scene& scene = state_.scene();
  std::vector<Rgb> result;
  for (const Object& object : scene.objects) {
    glm::dvec3 sum(0.0);
    double area = 0;
    for (uint32_t f = object.firstFace; f < object.firstFace + object.faceCount; ++f) {
      // Depth-first over the leaves of this face whose time range holds the frame.
      std::vector<std::pair<uint32_t, ParamPolygon>> stack{
          {f, ParamPolygon::wholeFace(scene.faces[f].vertexCount)}};
      while (!stack.empty()) {
        auto [e, domain] = stack.back();
        stack.pop_back();
        const Element& el = state_.hierarchy[e];
        if (frame < el.frameBegin || frame >= el.frameEnd) continue;
        if (el.isLeaf()) {
          const double a = state_.hierarchy.areaOf(f, domain);
          sum += a * glm::dvec3(state_.hierarchy.radiosityAt(e, frame));
          area += a;
        } else {
          for (int c = 0; c < childCount(el.split); ++c)
            stack.emplace_back(el.firstChild + c,
                               el.split == Split::Space ? domain.spaceChild(c) : domain);
        }
      }
    }
    result.push_back(area > 0 ? Rgb(sum / area) : Rgb(0.0f));
  }
  return result;
}

}  // namespace strad

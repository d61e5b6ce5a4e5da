// What a solve needs besides its hierarchy, in either mode: the scene placed at every frame,
// the settings resolved for each mode, and the visibility structures with the oracle that reads
// them. Built once, shared by every frame of a frame-by-frame solve and by both modes of a
// bench; their build time counts in each mode's total.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <mutex>

#include "solver/accel/visibility.h"
#include "solver/hr/hierarchical_solver.h"
#include "solver/hr/oracle.h"
#include "solver/util/timer.h"

namespace strad {

// The visibility structures over a window of frames and the oracle that reads them (with its
// own structures: occluders and motion volumes over the same frames).
class WindowStructures {
 public:
  WindowStructures(const Placement& placement, FrameWindow window, const std::string& oracle,
                   const SolverSettings& settings);

  const Visibility& visibility() const { return visibility_; }
  const Oracle& oracle() const { return *oracle_; }
  // Embree's bytes and the oracle's.
  uint64_t bytes() const { return visibility_.bytes() + oracle_->bytes(); }
  // Wall time spent building them.
  double buildSeconds() const { return buildSeconds_; }

 private:
  Clock::time_point start_ = Clock::now();  // first: the members below are built after it
  Visibility visibility_;
  std::unique_ptr<Oracle> oracle_;
  double buildSeconds_ = 0;
};

class SolveSetup {
 public:
  // `scene` must outlive the setup. Throws InputError for an unknown oracle, ResourceError when
  // the placement and the smallest visibility structures a solve would build (a space-time
  // window's, or every frame's) would not fit settings.maxMemoryBytes.
  SolveSetup(const Scene& scene, const SolverSettings& given);

  const Scene& scene() const { return *scene_; }
  // The settings a solve in `mode` runs with (resolveSettings): what the solver, the oracle and
  // the report read.
  const SolverSettings& settings(Mode mode) const { return settings_[size_t(mode)]; }
  const Placement& placement() const { return placement_; }
  int frames() const { return placement_.frames(); }

  // The structures over every frame, built on first use: a space-time solve in several windows
  // builds each window's instead (structuresFor) and never needs them. Throws ResourceError when
  // they would not fit settings.maxMemoryBytes.
  const WindowStructures& wholeAnimation() const;
  const Visibility& visibility() const { return wholeAnimation().visibility(); }
  const Oracle& oracle() const { return wholeAnimation().oracle(); }
  // A window's own, checked against the cap as the whole animation's are.
  std::unique_ptr<WindowStructures> structuresFor(FrameWindow window) const;

  // Wall time spent building the placement and resolving the settings.
  double placementSeconds() const { return placementSeconds_; }
  // That and the whole animation's structures' (built here when they are not yet).
  double buildSeconds() const { return placementSeconds_ + wholeAnimation().buildSeconds(); }

 private:
  Clock::time_point start_ = Clock::now();  // first: the members below are built after it
  const Scene* scene_;
  Placement placement_;
  std::array<SolverSettings, kModes.size()> settings_;  // by Mode
  std::string oracleName_;
  double placementSeconds_ = 0;
  mutable std::once_flag wholeBuilt_;
  mutable std::unique_ptr<WindowStructures> whole_;
};

// Hears each converged hierarchy before it is freed, with the frames it answers: every frame's
// one-frame hierarchy in frame-by-frame mode, each window's (the whole animation's when there is
// one) in space-time mode.
using SolutionObserver = std::function<void(const HierarchicalSolver&, FrameWindow)>;

}  // namespace strad

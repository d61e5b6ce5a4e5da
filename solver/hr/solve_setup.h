// What a solve needs besides its hierarchy, in either mode: the scene placed at every frame,
// the settings resolved for each mode, visibility over all frames and the oracle. Built once,
// shared by every frame of a frame-by-frame solve and by both modes of a bench; its build time
// counts in each mode's total.
#pragma once

#include <array>
#include <functional>
#include <memory>

#include "solver/accel/visibility.h"
#include "solver/hr/hierarchical_solver.h"
#include "solver/hr/oracle.h"
#include "solver/util/timer.h"

namespace strad {

class SolveSetup {
 public:
  // `scene` must outlive the setup. Throws InputError for an unknown oracle, ResourceError when
  // the visibility structures would not fit settings.maxMemoryBytes.
  SolveSetup(const Scene& scene, const SolverSettings& given);

  const Scene& scene() const { return *scene_; }
  // The settings a solve in `mode` runs with (resolveSettings): what the solver, the oracle and
  // the report read.
  const SolverSettings& settings(Mode mode) const { return settings_[size_t(mode)]; }
  const Placement& placement() const { return placement_; }
  const Visibility& visibility() const { return visibility_; }
  const Oracle& oracle() const { return *oracle_; }
  int frames() const { return placement_.frames(); }
  // Wall time spent building the placement, the visibility structure and the oracle.
  double buildSeconds() const { return buildSeconds_; }

 private:
  Clock::time_point start_ = Clock::now();  // first: the members below are built after it
  const Scene* scene_;
  Placement placement_;
  std::array<SolverSettings, kModes.size()> settings_;  // by Mode
  Visibility visibility_;
  std::unique_ptr<Oracle> oracle_;
  double buildSeconds_ = 0;
};

// Hears each converged hierarchy before it is freed, with the frames it answers: every frame's
// one-frame hierarchy in frame-by-frame mode, the whole animation's once in space-time mode.
using SolutionObserver = std::function<void(const HierarchicalSolver&, FrameWindow)>;

}  // namespace strad

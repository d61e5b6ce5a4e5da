// Hierarchical radiosity over a window of frames: initial links between faces that can see each
// other, then passes of refinement, each followed by the solution of the linear system on the
// links made so far, until a pass refines nothing at a converged solution (docs/formulation.md).
// The frame-by-frame baseline runs it on one-frame windows; the space-time mode on the whole
// animation. It runs the passes, refinement (hr/refiner.h) and the linear solve
// (hr/linear_solve.h), on the state they share (hr/solve_state.h), and keeps the solve's record.
#pragma once

#include <vector>

#include "solver/hr/hierarchy.h"
#include "solver/hr/linear_solve.h"
#include "solver/hr/link.h"
#include "solver/hr/oracle.h"
#include "solver/hr/refiner.h"
#include "solver/hr/solution.h"
#include "solver/hr/solve_state.h"

namespace strad {

class HierarchicalSolver {
 public:
  // `settings` as resolveSettings gives them (SolveSetup::settings): eps and minArea set.
  HierarchicalSolver(const Placement& placement, const Oracle& oracle,
                     const SolverSettings& settings, FrameWindow window);

  // Before solve(): splits every element in time down to one-frame leaves. The space-time
  // hierarchy then holds one independent frame-by-frame solution per frame (an equivalence of
  // docs/formulation.md, and the space-time method's worst case).
  void splitToOneFrameLeaves() { refiner_.splitToOneFrameLeaves(); }

  // Links the hierarchy's leaves, then iterates to convergence; progress, if given, hears
  // every refinement round and every iteration (its frames fields left to the caller).
  void solve(const Progress& progress = {});

  const Hierarchy& hierarchy() const { return state_.hierarchy; }
  const std::vector<Link>& links() const { return state_.links; }
  const PhaseTimes& timing() const { return timing_; }
  Counts counts() const;
  // Whether the solve ended at a step whose change is within --tolerance: not at the iteration
  // cap, nor stagnant at single precision (precisionLimited).
  bool converged() const { return converged_; }
  // Whether the solve stopped because single precision could not show the change --tolerance
  // asks at this reflectance: the stored radiosities stopped moving short of it.
  bool precisionLimited() const { return precisionLimited_; }
  // The last step's largest change, relative to the largest radiosity.
  double lastChange() const { return lastChange_; }
  // Accounted bytes of the elements and links held now, by kind and in all.
  HierarchyBytes bytesByKind() const;
  uint64_t bytes() const { return bytesByKind().total(); }
  // The peak of bytes() (with GMRES's scratch while it ran), and its kinds then.
  uint64_t peakBytes() const { return peakBytes_.total(); }
  const HierarchyBytes& peakBytesByKind() const { return peakBytes_; }
  // The peak bytes of the frame sample memo, which bytes() does not count.
  uint64_t peakSampleMemoBytes() const { return refiner_.peakSampleMemoBytes(); }

  // Area-weighted mean radiosity of every object at a frame of the window, from the leaves
  // whose time range holds the frame.
  std::vector<Rgb> objectRadiosity(int frame) const;

  // Two phases of an iteration, public so that benchmarks can time them on a solved
  // hierarchy: gather over every link (sum F B_sender into each receiver, in link order), then
  // push-pull (returns the largest change of a leaf's radiosity).
  void gather() { linearSolve_.gather(); }
  double pushPull() { return linearSolve_.pushPull(); }

 private:
  // The largest channel of any face's radiosity, its mean over the window under either time
  // basis: eps's "brightest" means the same for both.
  double largestRadiosity() const;
  double converge();
  // Records a step's change (relative to the largest radiosity) and reports progress.
  void noteChange(double change);
  void reportProgress() const;
  // Notes the bytes held now, with `scratch` bytes of the linear solve, for the peak; returns
  // them.
  uint64_t noteBytes(uint64_t scratch = 0);

  SolveState state_;
  PhaseTimes timing_;
  Refiner refiner_;
  LinearSolve linearSolve_;
  uint64_t passes_ = 0;
  HierarchyBytes peakBytes_;
  bool converged_ = false, precisionLimited_ = false;
  double lastChange_ = 0;
  Progress progress_;
};

}  // namespace strad

// The linear solve of hierarchical radiosity: B = E + rho F B on the links refinement has made
// so far (docs/formulation.md). A step gathers over every link and push-pulls the hierarchy
// (a Jacobi step); converge() solves the system with GMRES, its cycles each first removing the
// residual's uniform part.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "solver/hr/radiosity_line.h"
#include "solver/hr/solution.h"
#include "solver/hr/solve_state.h"

namespace strad {

class LinearSolve {
 public:
  // Steps add their gather and push-pull times to `timing`.
  LinearSolve(SolveState& state, PhaseTimes& timing);

  // Gather over every link: sums F B_sender into each receiver, in link order.
  void gather();
  // Push-pull: pushes each element's gathered light down to the leaves, reflected, adds the
  // emission there (unless !emit) and pulls the leaves' radiosities up; returns the largest
  // change of a leaf's radiosity.
  double pushPull(bool emit = true);
  // Gathers and push-pulls once (with !emit, without the emission: M B alone), a Jacobi step;
  // returns the largest change of a leaf.
  double jacobiStep(bool emit = true);
  // Solves the linear system of the current links with GMRES from the current radiosities
  // until the change one more step would make is below changeTarget; returns that change.
  // `scratch` hears the bytes GMRES's vectors hold, before the first cycle, and `cycleDone`
  // each cycle's change.
  double converge(const std::function<void(uint64_t)>& scratch,
                  const std::function<void(double)>& cycleDone);
  // The change below which the iteration stops: toleranceTarget, or where that is smaller, 4
  // float epsilons of the largest, where single precision storage stops the steps.
  double changeTarget(double largest) const;
  // Whether a step's change certifies the tolerance: it is within toleranceTarget, and that is
  // no finer than the half float epsilon of the largest below which a stored radiosity cannot
  // move. At rho near 1 the steps stall there with a change of 0 (B = 2^23 at rho 0.9999999),
  // while the error they leave is up to that resolution / (1 - rho).
  bool withinTolerance(double change, double largest) const;

  uint64_t iterations() const { return iterations_; }
  // Links gathered over, summed over the steps: the work of gather (and of push-pull, which
  // follows the links' receivers).
  uint64_t gatheredLinks() const { return gatheredLinks_; }
  // Accounted bytes of gather's sums.
  uint64_t bytes() const {
    return (gatherSums_.size() + gatherSlopes_.size()) * sizeof(glm::dvec3);
  }

 private:
  // The change of a step below which the error it leaves is within --tolerance, for a largest
  // radiosity: tolerance x largest x (1 - rho), the step contracting by the largest reflectance.
  double toleranceTarget(double largest) const;
  RadiosityLine pushPull(uint32_t e, uint32_t face, const ParamPolygon& domain,
                         const RadiosityLine& down, bool emit, double& maxChange);
  // The element's line pulled up from its children's (space: area-weighted; time:
  // TimeProjection).
  RadiosityLine parentLine(uint32_t e, uint32_t face, const ParamPolygon& domain,
                           const RadiosityLine* children) const;
  // Leaves' radiosities to and from GMRES's vectors, and the pull of leaves to their parents.
  void collectLeaves();
  void setLeaves(const std::vector<double>& x);
  void getLeaves(std::vector<double>& x) const;
  RadiosityLine pull(uint32_t e, uint32_t face, const ParamPolygon& domain);
  // Down the cluster tree from e: the light its clusters gathered, `above` that of e's
  // ancestors, into rootDown_ at the faces. Up it: each cluster's line, its children's mean by
  // area (a cluster has no spread: its links' bounds hold with its mean).
  void pushClusters(uint32_t e, const RadiosityLine& above);
  RadiosityLine pullClusters(uint32_t e);

  SolveState& state_;
  PhaseTimes& timing_;
  // Per element, the light its links gathered at the last gather, sum of F x B_sender, in
  // double; push-pull reads it (times the reflectance).
  std::vector<glm::dvec3> gatherSums_;
  std::vector<glm::dvec3> gatherSlopes_;  // the same for slopes, under the linear basis
  std::vector<uint32_t> leaves_;          // of the partition, in element order, for GMRES
  std::vector<uint32_t> slopedLeaves_;    // those of more than one frame, under the linear basis
  std::vector<RadiosityLine> rootDown_;   // per face, what its clusters pass it in push-pull
  uint64_t iterations_ = 0;
  uint64_t gatheredLinks_ = 0;
};

}  // namespace strad

// A solve's modelled work: its counts weighted by unit costs, in seconds of one thread. A time
// moves with the machine's load by tens of percent from run to run; the counts do not (the same
// input and settings give the same counts, at any thread count), so ratios of modelled work
// survive noise, and compare solves made on different machines.
//
// The unit costs are strad_micro's BM_UnitCosts (bench/unit_costs_bench.cpp): each phase's time
// in real solves of ACTOR over the counts of the work it did, per mode, since a form factor
// sample costs space-time more bookkeeping (frames to choose, a line to fit, the memo) than it
// costs frame by frame. They are constants here, measured once, so that the work of a report
// does not depend on where it was computed; docs/accuracy.md ("Modelled work") says how well
// they predict the measured times.
#pragma once

#include "solver/hr/mode.h"
#include "solver/hr/solution.h"

namespace strad {

// Seconds per unit of work, on one thread.
struct UnitCosts {
  double ray_s = 0;           // a shadow ray (visibility_s / rays)
  double formFactor_s = 0;    // a form factor sample with the estimate's bookkeeping around it
                              // ((form_factor_s + refine_overhead_s) / form_factors)
  double gatheredLink_s = 0;  // a link in one step of gather and push-pull
                              // ((gather_s + push_pull_s) / gathered_links)
};

// Measured by `strad_micro --benchmark_filter=BM_UnitCosts` (medians of 3) on the 2-core AMD
// EPYC machine that made the committed reports, with the commit that brought them in: at each
// mode's defaults, the constant basis.
UnitCosts unitCosts(Mode mode);

struct ModelledWork {
  double rays_s = 0, formFactors_s = 0, gather_s = 0;
  double total_s() const { return rays_s + formFactors_s + gather_s; }
};

ModelledWork modelledWork(const Counts& counts, const UnitCosts& costs);
inline ModelledWork modelledWork(const Counts& counts, Mode mode) {
  return modelledWork(counts, unitCosts(mode));
}

}  // namespace strad

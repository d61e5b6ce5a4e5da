#include "solver/analysis/work_model.h"

namespace strad {

UnitCosts unitCosts(Mode mode) {
  return mode == Mode::SpaceTime ? UnitCosts{163.5e-9, 2682.5e-9, 7.58e-9}
                                 : UnitCosts{162.6e-9, 2335.5e-9, 6.91e-9};
}

ModelledWork modelledWork(const Counts& counts, const UnitCosts& costs) {
  return {double(counts.rays) * costs.ray_s, double(counts.formFactors) * costs.formFactor_s,
          double(counts.gatheredLinks) * costs.gatheredLink_s};
}

}  // namespace strad

#include "solver/analysis/work_model.h"

namespace strad {

ModelledWork modelledWork(const Counts& counts, const UnitCosts& costs) {
  return {double(counts.rays) * costs.ray_s, double(counts.formFactors) * costs.formFactor_s,
          double(counts.gatheredLinks) * costs.gatheredLink_s};
}

}  // namespace strad

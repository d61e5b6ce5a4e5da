// The splits refinement plans (hr/refinement_plan.h), made on the hierarchy, and their counts:
// an element split in space or in time, a link pushed down to children that exist, overlays
// made or split (hr/overlays.h).
#pragma once

#include <cstdint>
#include <vector>

#include "solver/hr/hierarchy.h"
#include "solver/hr/refinement_plan.h"
#include "solver/hr/solution.h"

namespace strad {

class Splitter {
 public:
  explicit Splitter(Hierarchy& hierarchy) : hierarchy_(hierarchy) {}

  // Makes the split the plan asks of its element where it is missing and appends to `takers`
  // the elements that take the link over.
  void splitFor(const Refinement& plan, std::vector<uint32_t>& takers);
  // Splits every element in time down to one-frame leaves.
  void splitToOneFrameLeaves();
  // Sets the split counts of `counts`.
  void count(Counts& counts) const;

 private:
  void splitOverlayFor(uint32_t overlay, Split split, std::vector<uint32_t>& takers);
  // Counts a new group of four overlays from `first` and covers them in the partition.
  void coverOverlays(uint32_t first);

  Hierarchy& hierarchy_;
  uint64_t spaceSplits_ = 0, timeSplits_ = 0, pushdowns_ = 0, overlaySplits_ = 0;
};

}  // namespace strad

// A solve's accounted bytes by kind (SPEC section 3's memory.hierarchy_bytes, broken down):
// what each structure of the solver holds, summed at the moment their total peaked.
#pragma once

#include <cstdint>
#include <type_traits>

namespace strad {

// A solve's accounted bytes by kind, at the moment they peaked: what hierarchy_bytes adds up.
struct HierarchyBytes {
  uint64_t elements = 0;          // the element pool
  uint64_t elementSlopes = 0;     // the linear time basis's slope per element
  uint64_t radiositySpreads = 0;  // per element, for the receivers' error bounds
  uint64_t overlays = 0;          // the overlays' index and what each covers
  uint64_t clusterTree = 0;       // the tree's nodes and its faces
  uint64_t clusterState = 0;      // clusters' reflectance and whether they send
  uint64_t links = 0;             // the link array
  uint64_t linkSlopes = 0;        // the linear time basis's form-factor slope per link
  uint64_t refinement = 0;        // the refinement plan's budgets and strays
  uint64_t gatherSums = 0;        // the double-precision gather sums per element
  uint64_t solveScratch = 0;      // GMRES's vectors, while it runs
  uint64_t total() const;
};

template <typename Visit, typename... B>
void forEachField(Visit&& visit,
                  B&... b) requires(std::is_same_v<std::remove_const_t<B>, HierarchyBytes>&&...) {
  visit("elements", b.elements...);
  visit("element_slopes", b.elementSlopes...);
  visit("radiosity_spreads", b.radiositySpreads...);
  visit("overlays", b.overlays...);
  visit("cluster_tree", b.clusterTree...);
  visit("cluster_state", b.clusterState...);
  visit("links", b.links...);
  visit("link_slopes", b.linkSlopes...);
  visit("refinement", b.refinement...);
  visit("gather_sums", b.gatherSums...);
  visit("solve_scratch", b.solveScratch...);
}

}  // namespace strad

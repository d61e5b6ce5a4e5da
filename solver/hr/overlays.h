// Overlays (element.h): a time-split element split in space without pushing its links down to
// every time child (the paper's future work 2; docs/oracles.md, "Competing subdivisions"). An
// overlay relays: its links' light goes to the elements of the partition it covers, and its
// radiosity is their mean.
#pragma once

#include <array>
#include <vector>

#include "solver/hr/hierarchy.h"

namespace strad {

// Space-splits the partition's leaves on the way from an overlay's anchor down to its domain,
// so that at every frame of its life an element of the partition has exactly its domain (its
// links' light then lands where they computed it). Returns the number of splits made.
uint64_t coverInPartition(Hierarchy& h, uint32_t overlay);

// The overlay's domain over each of its anchor's two time children: an element of the
// partition where no time split lies on the way down to the domain, else an overlay of the
// time-split element on the way (made if need be). A link on an overlay that asks for a time
// split moves to these.
std::array<uint32_t, 2> timeHalvesOf(Hierarchy& h, uint32_t overlay);

// Per overlay, the elements of the partition it covers, each with the share of its area that
// the overlay's domain is (1, or less for a leaf coarser than the domain). Rebuilt whenever
// the hierarchy changed.
class OverlayCover {
 public:
  void rebuild(const Hierarchy& h);
  // Adds each overlay's gathered light to the elements it covers, weighted by their shares;
  // under the linear basis its slope too (`slopes`, empty otherwise), each element taking the
  // overlay's line over its own frames.
  void scatter(const Hierarchy& h, std::vector<glm::dvec3>& gathered,
               std::vector<glm::dvec3>& slopes) const;
  // Sets each overlay's radiosity to the mean over its life of the elements it covers (under
  // the linear basis, the projection of their lines onto its own).
  void pull(Hierarchy& h) const;
  // Sets each overlay's spread: how far the elements it covers and their descendants stray
  // from its radiosity.
  void spread(const Hierarchy& h, std::vector<float>& spread) const;
  uint64_t bytes() const;

 private:
  struct Covered {
    uint32_t element;
    float share;
  };
  std::vector<uint32_t> overlays_, start_{0};
  std::vector<Covered> covered_;
};

}  // namespace strad

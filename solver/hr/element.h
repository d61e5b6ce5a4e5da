// A hierarchical element: a piece of one input face over a range of whole frames. Its geometry
// is not stored: it follows from the face, the path of space splits from the face's root, and
// the motion (time children share their parent's geometry, as in the paper's section 5.1).
#pragma once

#include <cstdint>
#include <limits>

#include "solver/hr/time_basis.h"
#include "solver/util/geometry.h"

namespace strad {

inline constexpr uint32_t kNoElement = std::numeric_limits<uint32_t>::max();

// A cluster (hr/cluster_tree.h) is split once and for all: its two children are elements of
// the tree, not contiguous in the pool.
enum class Split : uint8_t { None, Space, Time, Cluster };

// Space splits make four children (quadtree); time splits two (at the frame boundary nearest
// the middle). Children are contiguous from firstChild; a cluster's are its tree's.
inline constexpr int childCount(Split s) {
  return s == Split::Space ? 4 : s == Split::Time ? 2 : 0;
}

// The elements of the partition cover each face's surface and life once: their leaves hold the
// solution. An overlay is a space quadrant of a time-split element (or of an overlay) over
// that element's whole life, made so that a link wanting a space split of a time-split element
// need not be pushed down to every time child (the paper's future work 2). Overlays only
// relay: the light their links gather goes to the elements of the partition they cover, and
// their radiosity is those elements' mean. They are never split in time.

struct Element {
  uint32_t parent = kNoElement;
  uint32_t firstChild = kNoElement;
  uint16_t frameBegin = 0;  // time range [frameBegin, frameEnd)
  uint16_t frameEnd = 1;
  Split split = Split::None;
  uint8_t overlayQuadrant = kInPartition;  // an overlay's quadrant of its parent's domain
  Rgb radiosity{0.0f};                     // B, the solution (its mean over the frames)

  static constexpr uint8_t kInPartition = 255;

  bool isLeaf() const { return split == Split::None; }
  bool isOverlay() const { return overlayQuadrant != kInPartition; }
  int frameCount() const { return frameEnd - frameBegin; }
  FrameSpan frames() const { return {frameBegin, frameEnd}; }
};

// An element's identity that is the same in every solve of the same scene: the face, the
// quadtree path (two bits a level, root first) and the time range. Frame-by-frame solutions
// share the keys of elements that cover the same piece of surface.
struct ElementKey {
  uint32_t face = 0;
  uint8_t level = 0;
  uint64_t path = 0;
  uint16_t frameBegin = 0, frameEnd = 0;
  bool operator==(const ElementKey&) const = default;
};

}  // namespace strad

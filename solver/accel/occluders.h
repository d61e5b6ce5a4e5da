// Which faces may block the segments of a shaft: a bounding volume hierarchy over the static
// faces, and the moving objects' motion volumes. A link whose shaft no face enters needs no
// shadow ray; one whose shaft no face enters over a range of frames has the same (full)
// visibility at all of them.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/accel/motion_volumes.h"
#include "solver/accel/shaft.h"
#include "solver/scene/placement.h"

namespace strad {

class Occluders {
 public:
  // Over a window of the placement's frames (MotionVolumes).
  Occluders(const Placement& placement, FrameWindow window);
  // The bytes of the tree, the boxes and the motion volumes.
  uint64_t bytes() const;

  const MotionVolumes& volumes() const { return volumes_; }

  // True when some face other than faceA and faceB (the shaft's own faces, which cannot
  // block segments that leave their fronts) enters the shaft at `frame`. Thread-safe.
  bool mayBlock(const Shaft& shaft, int frame, uint32_t faceA, uint32_t faceB) const;
  // The same at any frame of [begin, end): the moving faces by the volumes they sweep.
  bool mayBlockDuring(const Shaft& shaft, int begin, int end, uint32_t faceA, uint32_t faceB) const;

 private:
  struct Node {
    BoundingBox box;
    uint32_t first = 0, count = 0;  // a leaf's faces in faces_; 0 for an inner node
    uint32_t right = 0;             // an inner node's second child (the first follows it)
  };
  uint32_t build(uint32_t first, uint32_t count);
  bool staticFaceMayBlock(const Shaft& shaft, uint32_t faceA, uint32_t faceB) const;

  const Placement* placement_;
  MotionVolumes volumes_;
  std::vector<uint32_t> faces_;     // the static faces, in the hierarchy's order
  std::vector<BoundingBox> boxes_;  // of faces_, placed
  std::vector<Node> nodes_;         // nodes_[0] the root
};

}  // namespace strad

// Motion volumes: the space each moving object sweeps over any range of frames (a sparse table
// of its boxes at the frames). They tell the oracle when a link's shaft can be crossed by
// something that moves differently, so that time is sampled where visibility may change and
// nowhere else, and bound how much it can change (the paper's future work: "motion volumes
// instead of sampled visibility").
#pragma once

#include <vector>

#include "solver/accel/shaft.h"
#include "solver/scene/frame_window.h"
#include "solver/scene/placement.h"

namespace strad {

class MotionVolumes {
 public:
  // Over a window of the placement's frames, which keep their numbers: queries lie within it.
  MotionVolumes(const Placement& placement, FrameWindow window);

  struct Mover {
    uint32_t group = 0;  // its motion group (Placement::motionGroup)
    uint32_t firstFace = 0, faceCount = 0;
  };
  const std::vector<Mover>& movers() const { return movers_; }
  // What the table holds: the bytes of its boxes.
  uint64_t bytes() const;
  // The box mover m sweeps over frames [begin, end), begin < end.
  BoundingBox swept(size_t m, int begin, int end) const;

  // The frames of [begin, end), in increasing order, at which an object outside motion group
  // `group` may enter the shaft (its box at the frame is not outside it). Replaces `frames`.
  void framesCrossing(const Shaft& shaft, uint32_t group, int begin, int end,
                      std::vector<int>& frames) const;

 private:
  std::vector<Mover> movers_;
  int firstFrame_ = 0;  // the window's
  // sweeps_[m][l][k]: the box mover m sweeps over the window's frames [k, k + 2^l) (counted
  // from firstFrame_); any range is the union of two of a level.
  std::vector<std::vector<std::vector<BoundingBox>>> sweeps_;
};

}  // namespace strad

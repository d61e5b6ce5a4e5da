// Visibility between points on surfaces, at any frame of the animation, traced by Embree.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "solver/scene/frame_window.h"
#include "solver/scene/placement.h"

namespace strad {

// A shadow segment from a point on one surface to a point on another.
struct Segment {
  Vec3 from, to;
};

// How the moving faces' positions at the frames are given to Embree (docs/visibility.md
// compares them).
enum class VisibilityLayout {
  // One BVH per run of at most 129 consecutive frames (Embree's limit on time steps), a single
  // one for up to 129: each moving face has one vertex time step per frame and a query at frame
  // k traces at the time of its step, where it is exact.
  MotionBlur,
  // One BVH per frame over the moving faces, with the static faces' BVH instanced into each.
  PerFrame,
};

class Visibility {
 public:
  // Builds acceleration structures answering queries at every frame of `placement`, or of a
  // window of its frames (the frames keep their numbers): motion blur (faster on the ACTOR scene
  // than a BVH per frame, and smaller). A solve in windows builds each window's in turn, so that
  // their memory follows the window, not the animation.
  explicit Visibility(const Placement& placement,
                      VisibilityLayout layout = VisibilityLayout::MotionBlur);
  Visibility(const Placement& placement, FrameWindow window,
             VisibilityLayout layout = VisibilityLayout::MotionBlur);
  // About the bytes the default layout takes for `scene` over `frames` frames (all of them by
  // default), before building it (it grows with frames times moving faces).
  static uint64_t estimatedBytes(const Scene& scene, int frames = 0);
  ~Visibility();
  Visibility(const Visibility&) = delete;
  Visibility& operator=(const Visibility&) = delete;

  // True when something blocks the open segment (its end points, which lie on surfaces, are
  // excluded by a small relative offset). Thread-safe.
  bool occluded(const Segment& segment, int frame) const;
  // The same for many segments at one frame, traced in packets; writes one flag per segment.
  // Returns the number of unoccluded segments.
  int traceOccluded(std::span<const Segment> segments, int frame, std::span<bool> occluded) const;

  const Placement& placement() const { return *placement_; }
  FrameWindow window() const;
  // The bytes Embree holds for these structures (EmbreeDevice::bytes).
  uint64_t bytes() const;

 private:
  const Placement* placement_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strad

// Where every face is at every frame: the object poses sampled at the frame times.
#pragma once

#include <vector>

#include "solver/scene/scene.h"
#include "solver/util/bounding_box.h"

namespace strad {

class Placement {
 public:
  explicit Placement(const Scene& scene);
  // The bytes a Placement of `scene` holds: a pose per moving object and frame.
  static uint64_t estimatedBytes(const Scene& scene);

  const Scene& scene() const { return *scene_; }
  // Every face at every frame lies in this box; Embree is given coordinates relative to its
  // centre, where single precision is finest (accel/embree_device.h).
  const BoundingBox& bounds() const { return bounds_; }
  Vec3 centre() const;
  int frames() const { return scene_->animation.frames; }
  // The world-space polygon of a face at frame k.
  Polygon facePolygon(uint32_t face, int frame) const;
  const Pose& pose(uint32_t object, int frame) const;
  bool objectMoves(uint32_t object) const { return moves_[object]; }
  bool faceMoves(uint32_t face) const { return moves_[scene_->faces[face].object]; }
  // Objects with the same pose at every frame share a motion group; static objects are group 0.
  uint32_t motionGroup(uint32_t object) const { return groups_[object]; }
  uint32_t faceMotionGroup(uint32_t face) const { return groups_[scene_->faces[face].object]; }
  // True when two faces keep the same relative position over all frames (the same motion
  // group): their kernel does not vary in time.
  bool moveTogether(uint32_t faceA, uint32_t faceB) const {
    return faceMotionGroup(faceA) == faceMotionGroup(faceB);
  }
  // True when some two objects are in different motion groups: only then does any form factor
  // or visibility change over the animation.
  bool hasRelativeMotion() const;

 private:
  const Scene* scene_;
  std::vector<std::vector<Pose>> poses_;  // [object][frame]; one entry for a static object
  std::vector<bool> moves_;
  std::vector<uint32_t> groups_;
  BoundingBox bounds_;
};

}  // namespace strad

// What Visibility and RayCaster share of Embree: one device with its error log, and the quad
// geometry that holds the scene's faces (internal to the accel layer: nothing above it sees
// Embree).
#pragma once

#include <embree3/rtcore.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "solver/scene/placement.h"

namespace strad {

// Embree asserts that every component of a ray's origin and direction is at most its
// FLT_LARGE in magnitude (a NaN fails too), and Debian's build keeps the assertion: a ray
// beyond it aborts the process. Rays are checked against it before they are traced.
constexpr float kEmbreeLargestRayComponent = 1.844e18f;

inline bool withinEmbreeRange(float component) {
  return std::abs(component) <= kEmbreeLargestRayComponent;
}

class EmbreeDevice {
 public:
  // Throws ResourceError when Embree cannot create a device (it fails for want of memory or
  // threads, as under `ulimit -v`).
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  // Embree reports errors through a callback, not by return: throws the first one recorded
  // (ResourceError when it was for memory or threads, std::runtime_error otherwise).
  void throwIfError();
  // True once Embree has reported an error. Its objects must then be left unreleased: Embree
  // calls std::terminate releasing what a build cut short by a failed allocation left behind
  // (seen under `ulimit -v`), and the run is ending anyway.
  bool failed() const;
  // The bytes Embree holds for this device now (its memory monitor's count: the BVHs, the
  // geometry's buffers and the builders' scratch while they run).
  uint64_t bytes() const { return uint64_t(std::max<int64_t>(0, bytes_.load())); }

 private:
  static void record(void* self, RTCError code, const char* message);
  static bool count(void* self, ssize_t bytes, bool post);

  RTCDevice device_ = nullptr;
  mutable std::mutex mutex_;
  RTCError firstCode_ = RTC_ERROR_NONE;
  std::string first_;
  std::atomic<int64_t> bytes_ = 0;
};

// A quad geometry over `faces`, primitive i being faces[i] (a triangle is a quad whose last
// corner repeats the third, which Embree hits as its first triangle with barycentric (u, v)),
// with one vertex time step per entry of `stepFrames` holding the faces placed at that frame.
// Coordinates are relative to placement.centre(): Embree's floats are finest near 0, so a scene
// far from the origin is traced as well as one at it (rays must be given relative to it too).
// Committed; the caller attaches and releases it.
RTCGeometry newFaceGeometry(RTCDevice device, const Placement& placement,
                            const std::vector<uint32_t>& faces, const std::vector<int>& stepFrames);

}  // namespace strad

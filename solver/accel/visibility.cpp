#include "solver/accel/visibility.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/accel/embree_device.h"

namespace strad {

namespace {

// The open segment excludes this fraction of its length at each end, so that its end points do
// not hit the faces they lie on.
constexpr float kEndOffset = 1e-4f;
// Packets of 16 trace twice as many rays per second as single rays here, and more than packets
// of 8 (docs/visibility.md).
constexpr int kPacketSize = 16;

// Measured with Embree 3.13 here, 2,000 to 65,535 frames: a per-frame scene costs 7 to 8 KiB
// and a moving face about 170 bytes in each frame. Rounded up, so the estimate bounds the cost.
constexpr uint64_t kBytesPerFrameScene = 12 << 10;
constexpr uint64_t kBytesPerFaceStep = 256;

// The ray time that selects motion step k of `steps` exactly: Embree finds the step as
// floor(time * (steps - 1)) in single precision, so k / (steps - 1) rounded down would land in
// step k - 1 with a blend weight of almost 1. Nudge it up until the product reaches k.
float stepTime(int k, int steps) {
  if (steps <= 1) return 0.0f;
  const float segments = float(steps - 1);
  float time = float(k) / segments;
  while (time * segments < float(k)) time = std::nextafter(time, 2.0f);
  return std::min(time, 1.0f);
}

// A ray's origin (relative to the scene's centre, as the geometry) and unnormalised direction,
// in Embree's single precision.
struct RayFields {
  float org[3], dir[3];
};

// Returns false for a zero-length segment, which nothing can block. Throws on input beyond
// what Embree traces (withinEmbreeRange: NaN, infinite, or a component over 1.8e18 in single
// precision), which it would abort the process on.
bool segmentToRay(const Segment& segment, const Vec3& centre, RayFields& ray) {
  bool inRange = true;
  for (int i = 0; i < 3; ++i) {
    ray.org[i] = float(segment.from[i] - centre[i]);
    ray.dir[i] = float(segment.to[i] - segment.from[i]);
    inRange &= withinEmbreeRange(ray.org[i]) & withinEmbreeRange(ray.dir[i]);
  }
  if (!inRange)
    throw std::invalid_argument(
        "visibility: a segment beyond what Embree traces (not finite, or a coordinate over "
        "1.8e18 in single precision)");
  return ray.dir[0] != 0.0f || ray.dir[1] != 0.0f || ray.dir[2] != 0.0f;
}

}  // namespace

struct Visibility::Impl {
  EmbreeDevice device;
  RTCScene staticScene = nullptr;  // where there are several scenes: instanced into each
  std::vector<RTCScene> scenes;    // each for framesPerScene consecutive frames, the last fewer
  std::vector<float> rayTimes;     // per frame of the window
  FrameWindow window;
  int framesPerScene = 1;

  ~Impl() {
    if (device.failed()) return;  // see EmbreeDevice::failed
    for (RTCScene scene : scenes) rtcReleaseScene(scene);
    if (staticScene) rtcReleaseScene(staticScene);
  }

  RTCScene newScene(RTCBuildQuality quality) const {
    RTCScene scene = rtcNewScene(device.get());
    rtcSetSceneBuildQuality(scene, quality);
    return scene;
  }
  // The scene takes its own reference to the geometry.
  static void attachAndRelease(RTCScene scene, RTCGeometry geometry) {
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  RTCGeometry newStaticInstance() const;
  // With several scenes to build, the static faces' BVH to instance into each; null without.
  RTCGeometry sharedStaticFaces(const Placement& placement,
                                const std::vector<uint32_t>& staticFaces);
  void buildMotionBlur(const Placement& placement, const std::vector<uint32_t>& staticFaces,
                       const std::vector<uint32_t>& movingFaces);
  void buildPerFrame(const Placement& placement, const std::vector<uint32_t>& staticFaces,
                     const std::vector<uint32_t>& movingFaces);

  // The frame's place in the window; std::out_of_range outside it.
  int offsetOf(int frame) const {
    if (frame < window.begin || frame >= window.end)
      throw std::out_of_range("visibility: frame " + std::to_string(frame) + " outside [" +
                              std::to_string(window.begin) + ", " + std::to_string(window.end) +
                              ")");
    return frame - window.begin;
  }
  RTCScene sceneAt(int offset) const { return scenes[size_t(offset / framesPerScene)]; }
};

// Runs of at most RTC_MAX_TIME_STEP_COUNT frames, each a BVH with one vertex time step per
// frame, as equal as whole frames allow: a long animation's BVHs then cost what its moving
// faces' steps cost, not a scene per frame (3,000 frames of ACTOR: 24 scenes, not 3,000).
void Visibility::Impl::buildMotionBlur(const Placement& placement,
                                       const std::vector<uint32_t>& staticFaces,
                                       const std::vector<uint32_t>& movingFaces) {
  const int frames = window.count();
  const int runs = movingFaces.empty() ? 1 : (frames - 1) / RTC_MAX_TIME_STEP_COUNT + 1;
  framesPerScene = (frames - 1) / runs + 1;
  RTCGeometry instance = runs > 1 ? sharedStaticFaces(placement, staticFaces) : nullptr;
  for (int begin = 0; begin < frames; begin += framesPerScene) {
    const int end = std::min(frames, begin + framesPerScene);
    const int steps = movingFaces.empty() ? 1 : end - begin;
    RTCScene scene = newScene(RTC_BUILD_QUALITY_MEDIUM);
    if (instance)
      rtcAttachGeometry(scene, instance);
    else if (!staticFaces.empty())
      attachAndRelease(scene, newFaceGeometry(device.get(), placement, staticFaces, {0}));
    if (!movingFaces.empty()) {
      std::vector<int> stepFrames(steps);
      for (int k = 0; k < steps; ++k) stepFrames[k] = window.begin + begin + k;
      attachAndRelease(scene, newFaceGeometry(device.get(), placement, movingFaces, stepFrames));
    }
    rtcCommitScene(scene);
    scenes.push_back(scene);
    for (int k = begin; k < end; ++k) rayTimes.push_back(stepTime(k - begin, steps));
  }
  if (instance) rtcReleaseGeometry(instance);
}

RTCGeometry Visibility::Impl::sharedStaticFaces(const Placement& placement,
                                                const std::vector<uint32_t>& staticFaces) {
  if (staticFaces.empty()) return nullptr;
  staticScene = newScene(RTC_BUILD_QUALITY_MEDIUM);
  attachAndRelease(staticScene, newFaceGeometry(device.get(), placement, staticFaces, {0}));
  rtcCommitScene(staticScene);
  return newStaticInstance();
}

RTCGeometry Visibility::Impl::newStaticInstance() const {
  RTCGeometry instance = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(instance, staticScene);
  const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
  rtcCommitGeometry(instance);
  return instance;
}

// The static faces' BVH is built once and instanced into every frame's scene, so that each
// frame builds only the moving faces (three times faster to build than repeating the static
// faces in every frame, and no slower to trace: docs/visibility.md).
void Visibility::Impl::buildPerFrame(const Placement& placement,
                                     const std::vector<uint32_t>& staticFaces,
                                     const std::vector<uint32_t>& movingFaces) {
  const int frames = window.count();
  rayTimes.assign(frames, 0.0f);
  framesPerScene = movingFaces.empty() ? frames : 1;
  if (movingFaces.empty()) {
    RTCScene scene = newScene(RTC_BUILD_QUALITY_MEDIUM);
    if (!staticFaces.empty())
      attachAndRelease(scene, newFaceGeometry(device.get(), placement, staticFaces, {0}));
    rtcCommitScene(scene);
    scenes.push_back(scene);
    return;
  }
  RTCGeometry instance = sharedStaticFaces(placement, staticFaces);
  for (int k = 0; k < frames; ++k) {
    RTCScene scene = newScene(RTC_BUILD_QUALITY_MEDIUM);
    if (instance) rtcAttachGeometry(scene, instance);
    attachAndRelease(scene,
                     newFaceGeometry(device.get(), placement, movingFaces, {window.begin + k}));
    rtcCommitScene(scene);
    scenes.push_back(scene);
  }
  if (instance) rtcReleaseGeometry(instance);
}

Visibility::Visibility(const Placement& placement, VisibilityLayout layout)
    : Visibility(placement, FrameWindow{0, placement.frames()}, layout) {}

Visibility::Visibility(const Placement& placement, FrameWindow window, VisibilityLayout layout)
    : placement_(&placement), impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  if (window.begin < 0 || window.end > placement.frames() || window.count() < 1)
    throw std::invalid_argument("visibility: a window needs a frame of the animation");
  impl.window = window;
  std::vector<uint32_t> staticFaces, movingFaces;
  for (uint32_t f = 0; f < placement.scene().faces.size(); ++f)
    (placement.faceMoves(f) ? movingFaces : staticFaces).push_back(f);
  if (layout == VisibilityLayout::MotionBlur)
    impl.buildMotionBlur(placement, staticFaces, movingFaces);
  else
    impl.buildPerFrame(placement, staticFaces, movingFaces);
  impl.device.throwIfError();
}

uint64_t Visibility::estimatedBytes(const Scene& scene, int windowFrames) {
  uint64_t movingFaces = 0;
  for (const Object& object : scene.objects)
    if (!object.motion.isStatic()) movingFaces += object.faceCount;
  const uint64_t frames = uint64_t(windowFrames > 0 ? windowFrames : scene.animation.frames);
  const uint64_t scenes = movingFaces == 0 ? 1 : (frames - 1) / RTC_MAX_TIME_STEP_COUNT + 1;
  return scenes * kBytesPerFrameScene +
         (uint64_t(scene.faces.size()) + movingFaces * frames) * kBytesPerFaceStep;
}

Visibility::~Visibility() = default;

FrameWindow Visibility::window() const {
  return impl_->window;
}

uint64_t Visibility::bytes() const {
  return impl_->device.bytes();
}

bool Visibility::occluded(const Segment& segment, int frame) const {
  const int offset = impl_->offsetOf(frame);
  RayFields fields;
  if (!segmentToRay(segment, placement_->centre(), fields)) return false;
  RTCRay ray;
  ray.org_x = fields.org[0], ray.org_y = fields.org[1], ray.org_z = fields.org[2];
  ray.dir_x = fields.dir[0], ray.dir_y = fields.dir[1], ray.dir_z = fields.dir[2];
  ray.tnear = kEndOffset;
  ray.tfar = 1.0f - kEndOffset;
  ray.time = impl_->rayTimes[offset];
  ray.mask = 0xFFFFFFFF;
  ray.id = 0;
  ray.flags = 0;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcOccluded1(impl_->sceneAt(offset), &context, &ray);
  return ray.tfar < 0.0f;  // a hit sets tfar to -inf
}

int Visibility::traceOccluded(std::span<const Segment> segments, int frame,
                              std::span<bool> occluded) const {
  const int offset = impl_->offsetOf(frame);
  if (occluded.size() < segments.size())
    throw std::invalid_argument("visibility: fewer result flags than segments");
  RTCScene scene = impl_->sceneAt(offset);
  const float time = impl_->rayTimes[offset];
  const Vec3 centre = placement_->centre();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  int unoccluded = 0;
  for (size_t first = 0; first < segments.size(); first += kPacketSize) {
    const size_t count = std::min<size_t>(kPacketSize, segments.size() - first);
    alignas(64) int valid[kPacketSize];
    alignas(64) RTCRay16 rays;
    for (int lane = 0; lane < kPacketSize; ++lane) {
      RayFields fields{{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};  // harmless for unused lanes
      valid[lane] =
          size_t(lane) < count && segmentToRay(segments[first + lane], centre, fields) ? -1 : 0;
      rays.org_x[lane] = fields.org[0], rays.org_y[lane] = fields.org[1];
      rays.org_z[lane] = fields.org[2];
      rays.dir_x[lane] = fields.dir[0], rays.dir_y[lane] = fields.dir[1];
      rays.dir_z[lane] = fields.dir[2];
      rays.tnear[lane] = kEndOffset;
      rays.tfar[lane] = 1.0f - kEndOffset;
      rays.time[lane] = time;
      rays.mask[lane] = 0xFFFFFFFF;
      rays.id[lane] = unsigned(lane);
      rays.flags[lane] = 0;
    }
    rtcOccluded16(valid, scene, &context, &rays);
    for (size_t lane = 0; lane < count; ++lane) {
      const bool blocked = valid[lane] && rays.tfar[lane] < 0.0f;
      occluded[first + lane] = blocked;
      unoccluded += !blocked;
    }
  }
  return unoccluded;
}

}  // namespace strad

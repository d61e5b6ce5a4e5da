#include "solver/accel/embree_device.h"

#include <algorithm>
#include <stdexcept>

#include "solver/util/error.h"

namespace strad {

namespace {

std::string describe(RTCError code, const char* message) {
  return "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

// Embree reports TBB's failure to start a worker thread ("pthread_create has failed: Resource
// temporarily unavailable") as an unknown error; it is a resource limit like memory.
bool isResourceFailure(RTCError code, const std::string& message) {
  return code == RTC_ERROR_OUT_OF_MEMORY ||
         (code == RTC_ERROR_UNKNOWN && message.find("pthread_create") != std::string::npos);
}

}  // namespace

EmbreeDevice::EmbreeDevice() {
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    throw ResourceError("Embree cannot create a device (error " +
                        std::to_string(int(rtcGetDeviceError(nullptr))) +
                        "): not enough memory or threads");
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::record, this);
  rtcSetDeviceMemoryMonitorFunction(device_, &EmbreeDevice::count, this);
}

EmbreeDevice::~EmbreeDevice() {
  if (!failed()) rtcReleaseDevice(device_);
}

bool EmbreeDevice::failed() const {
  std::lock_guard lock(mutex_);
  return !first_.empty();
}

void EmbreeDevice::record(void* self, RTCError code, const char* message) {
  auto* device = static_cast<EmbreeDevice*>(self);
  std::lock_guard lock(device->mutex_);
  if (!device->first_.empty()) return;
  device->firstCode_ = code;
  device->first_ = describe(code, message);
}

bool EmbreeDevice::count(void* self, ssize_t bytes, bool) {
  // Called from Embree's build threads: allocations positive, releases negative. Every
  // allocation is allowed; the memory cap is checked on estimates before building.
  static_cast<EmbreeDevice*>(self)->bytes_ += int64_t(bytes);
  return true;
}

void EmbreeDevice::throwIfError() {
  std::lock_guard lock(mutex_);
  if (first_.empty()) return;
  if (isResourceFailure(firstCode_, first_)) throw ResourceError(first_);
  throw std::runtime_error(first_);
}

RTCGeometry newFaceGeometry(RTCDevice device, const Placement& placement,
                            const std::vector<uint32_t>& faces,
                            const std::vector<int>& stepFrames) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_QUAD);
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), faces.size()));
  for (unsigned i = 0; i < faces.size(); ++i) {
    const bool triangle = placement.scene().faces[faces[i]].vertexCount == 3;
    *indices++ = 4 * i, *indices++ = 4 * i + 1, *indices++ = 4 * i + 2;
    *indices++ = triangle ? 4 * i + 2 : 4 * i + 3;
  }
  rtcSetGeometryTimeStepCount(geometry, unsigned(stepFrames.size()));
  for (unsigned step = 0; step < stepFrames.size(); ++step) {
    auto* xyz = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, step,
                                                            RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                            4 * faces.size()));
    for (uint32_t face : faces) {
      const Polygon polygon = placement.facePolygon(face, stepFrames[step]);
      for (int corner = 0; corner < 4; ++corner) {
        const Vec3 p = polygon.vertices[std::min(corner, polygon.count - 1)] - placement.centre();
        *xyz++ = float(p.x), *xyz++ = float(p.y), *xyz++ = float(p.z);
      }
    }
  }
  rtcCommitGeometry(geometry);
  return geometry;
}

}  // namespace strad

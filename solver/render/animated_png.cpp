#include "solver/render/animated_png.h"

#include <zlib.h>

#include <cstdlib>
#include <stdexcept>

namespace strad {

namespace {

constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
constexpr int kBytesPerPixel = 3;

void appendUint32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(char((v >> shift) & 0xff));
}

void appendUint16(std::string& out, uint16_t v) {
  out.push_back(char(v >> 8));
  out.push_back(char(v & 0xff));
}

uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return uint8_t(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

// One scanline under PNG filter `type` (0 none, 1 sub, 2 up, 4 Paeth), its filter byte first.
std::string filterRow(const uint8_t* row, const uint8_t* above, size_t bytes, int type) {
  std::string out(bytes + 1, '\0');
  out[0] = char(type);
  for (size_t i = 0; i < bytes; ++i) {
    const int left = i >= kBytesPerPixel ? row[i - kBytesPerPixel] : 0;
    const int up = above ? above[i] : 0;
    const int upLeft = above && i >= kBytesPerPixel ? above[i - kBytesPerPixel] : 0;
    const int predicted = type == 1   ? left
                          : type == 2 ? up
                          : type == 4 ? paeth(left, up, upLeft)
                                      : 0;
    out[i + 1] = char(uint8_t(row[i] - predicted));
  }
  return out;
}

// Sum of the bytes read as signed: the usual guess at which filter compresses best.
long filteredCost(const std::string& filtered) {
  long cost = 0;
  for (size_t i = 1; i < filtered.size(); ++i) cost += std::abs(int(int8_t(filtered[i])));
  return cost;
}

// The frame's scanlines, each under the filter that leaves the smallest bytes, deflated.
std::string compressedImage(const Image8& frame) {
  const size_t rowBytes = size_t(frame.width) * kBytesPerPixel;
  std::string filtered;
  filtered.reserve((rowBytes + 1) * frame.height);
  for (int y = 0; y < frame.height; ++y) {
    const uint8_t* row = frame.at(0, y);
    const uint8_t* above = y > 0 ? frame.at(0, y - 1) : nullptr;
    std::string best = filterRow(row, above, rowBytes, 0);
    long bestCost = filteredCost(best);
    for (int type : {1, 2, 4}) {
      std::string candidate = filterRow(row, above, rowBytes, type);
      const long cost = filteredCost(candidate);
      if (cost < bestCost) best = std::move(candidate), bestCost = cost;
    }
    filtered += best;
  }
  uLongf size = compressBound(uLong(filtered.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(filtered.data()), uLong(filtered.size()),
                Z_BEST_COMPRESSION) != Z_OK)
    throw std::runtime_error("animated PNG: zlib failed to compress a frame");
  out.resize(size);
  return out;
}

}  // namespace

AnimatedPng::AnimatedPng(int width, int height, int frameCount, uint16_t delayNum,
                         uint16_t delayDen)
    : width_(width),
      height_(height),
      frameCount_(frameCount),
      delayNum_(delayNum),
      delayDen_(delayDen),
      data_(kSignature, sizeof(kSignature) - 1) {
  if (width < 1 || height < 1 || frameCount < 1 || delayDen == 0)
    throw std::invalid_argument("animated PNG: empty size, no frame or a zero delay denominator");
  std::string header;
  appendUint32(header, uint32_t(width));
  appendUint32(header, uint32_t(height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filters, no interlace
  addChunk("IHDR", header);
  std::string control;
  appendUint32(control, uint32_t(frameCount));
  appendUint32(control, 0);  // plays: forever
  addChunk("acTL", control);
}

void AnimatedPng::addChunk(const char type[4], const std::string& data) {
  appendUint32(data_, uint32_t(data.size()));
  const std::string typed = std::string(type, 4) + data;
  data_ += typed;
  appendUint32(
      data_, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size()))));
}

void AnimatedPng::addFrame(const Image8& frame) {
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != size_t(width_) * height_ * kBytesPerPixel)
    throw std::invalid_argument("animated PNG: a frame of another size");
  if (added_ == frameCount_) throw std::logic_error("animated PNG: more frames than announced");
  std::string control;
  appendUint32(control, sequence_++);
  appendUint32(control, uint32_t(width_));
  appendUint32(control, uint32_t(height_));
  appendUint32(control, 0);  // x offset
  appendUint32(control, 0);  // y offset
  appendUint16(control, delayNum_);
  appendUint16(control, delayDen_);
  control += std::string("\x00\x00", 2);  // dispose: none; blend: replace
  addChunk("fcTL", control);
  // The first frame is the default image, which a viewer without APNG support shows.
  if (added_ == 0) {
    addChunk("IDAT", compressedImage(frame));
  } else {
    std::string data;
    appendUint32(data, sequence_++);
    addChunk("fdAT", data + compressedImage(frame));
  }
  ++added_;
}

std::string AnimatedPng::bytes() const {
  if (added_ != frameCount_)
    throw std::logic_error("animated PNG: " + std::to_string(added_) + " of " +
                           std::to_string(frameCount_) + " frames added");
  std::string out = data_;
  appendUint32(out, 0);
  out += "IEND";
  appendUint32(out, uint32_t(crc32(0, reinterpret_cast<const Bytef*>("IEND"), 4)));
  return out;
}

uint64_t AnimatedPng::boundBytes(int width, int height, int frameCount) {
  const uint64_t filtered = (uint64_t(width) * kBytesPerPixel + 1) * uint64_t(height);
  // zlib's compressBound, in 64 bits; then each frame's chunks (fcTL 38, fdAT's 16 more).
  const uint64_t deflated = filtered + (filtered >> 12) + (filtered >> 14) + (filtered >> 25) + 13;
  return 8 + 25 + 20 + 12 + uint64_t(frameCount) * (deflated + 38 + 16);
}

}  // namespace strad

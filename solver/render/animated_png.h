// An animated PNG (APNG): every frame a whole image, shown for the same time, looping. Browsers
// and Markdown viewers play it; a viewer without APNG support shows its first frame. Written with
// zlib, since Debian's libpng has no APNG support.
#pragma once

#include <cstdint>
#include <string>

#include "solver/render/image.h"

namespace strad {

class AnimatedPng {
 public:
  // frameCount frames of width x height 8-bit RGB, each shown for delayNum / delayDen seconds.
  // Throws std::invalid_argument on a size or count under 1, or a delay denominator of 0.
  AnimatedPng(int width, int height, int frameCount, uint16_t delayNum, uint16_t delayDen);

  // Throws std::invalid_argument for a frame of another size, std::logic_error past frameCount.
  void addFrame(const Image8& frame);
  // The file's bytes; throws std::logic_error unless every frame was added.
  std::string bytes() const;

  // The bytes of a movie of frameCount such frames at most (zlib's bound on each frame).
  static uint64_t boundBytes(int width, int height, int frameCount);

 private:
  void addChunk(const char type[4], const std::string& data);

  int width_, height_, frameCount_, added_ = 0;
  uint16_t delayNum_, delayDen_;
  uint32_t sequence_ = 0;  // of fcTL and fdAT chunks, shared, from 0
  std::string data_;       // the signature and every chunk so far
};

}  // namespace strad

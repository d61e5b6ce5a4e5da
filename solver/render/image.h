// Images of the solution: linear RGB radiosity per pixel, tone mapped to 8-bit sRGB and stored
// as PNG (libpng), plus the side-by-side comparison of two renderings (the paper's Fig. 4).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "solver/util/geometry.h"

namespace strad {

// Linear RGB, row 0 at the top.
class Image {
 public:
  Image() = default;
  Image(int width, int height, Rgb fill = Rgb(0.0f));

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb& at(int x, int y) { return pixels_[size_t(y) * width_ + x]; }
  const Rgb& at(int x, int y) const { return pixels_[size_t(y) * width_ + x]; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Rgb> pixels_;
};

// 8-bit sRGB-encoded RGB, row 0 at the top, three bytes a pixel.
struct Image8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;

  const uint8_t* at(int x, int y) const { return &rgb[3 * (size_t(y) * width + x)]; }
};

// One channel: scaled by the exposure, clamped to [0, 1], sRGB-encoded, rounded to 8 bits.
uint8_t toneMap(float linear, float exposure);
Image8 toneMap(const Image& image, float exposure);

// Writes the whole file or nothing (writeFileAtomically). Throws InputError(path, ...) when the
// file cannot be written.
void writePng(const Image8& image, const std::filesystem::path& path);
// Reads any PNG as 8-bit RGB. Throws InputError(path, ...) when it cannot.
Image8 readPng(const std::filesystem::path& path);

// The bytes that rendering one width x height frame and writing it as a PNG hold at their
// peak, estimated: the linear image (for a side-by-side comparison, both renderings and the
// three panels composed of them), its 8-bit image and the PNG's bytes (taken as large as the
// 8-bit image: PNG's compression can gain nothing on noise).
uint64_t estimatedFrameBytes(int width, int height, bool sideBySide);

// The width of a side-by-side comparison of two images `width` wide.
int sideBySideWidth(int width);

// Three panels left to right, separated by black gaps: a, b, and |a - b| times
// differenceScale (per channel), for comparing the frame-by-frame and space-time renderings of
// a frame. The images must have the same size.
Image composeSideBySide(const Image& a, const Image& b, float differenceScale);

}  // namespace strad

#include "solver/render/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/util/atomic_file.h"
#include "solver/util/error.h"

namespace strad {

namespace {

// Black columns between the panels of a side-by-side comparison.
constexpr int kPanelGap = 4;

// The sRGB transfer function (IEC 61966-2-1) of a value in [0, 1].
float encodeSrgb(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1 / 2.4f) - 0.055f;
}

}  // namespace

Image::Image(int width, int height, Rgb fill)
    : width_(width), height_(height), pixels_(size_t(width) * size_t(height), fill) {
  if (width < 0 || height < 0) throw std::invalid_argument("image: negative size");
}

uint8_t toneMap(float linear, float exposure) {
  float scaled = linear * exposure;
  // NaN compares false: it becomes black rather than an undefined conversion.
  scaled = scaled > 0 ? std::min(scaled, 1.0f) : 0.0f;
  return uint8_t(std::lround(255.0f * encodeSrgb(scaled)));
}

Image8 toneMap(const Image& image, float exposure) {
  Image8 out;
  out.width = image.width();
  out.height = image.height();
  out.rgb.reserve(size_t(out.width) * out.height * 3);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int c = 0; c < 3; ++c) out.rgb.push_back(toneMap(image.at(x, y)[c], exposure));
  return out;
}

void writePng(const Image8& image, const std::filesystem::path& path) {
  const std::string where = path.string();
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != size_t(image.width) * image.height * 3)
    throw std::invalid_argument("writePng: empty or inconsistent image");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  // Encoded in memory first (the size, then the bytes), then written whole or not at all.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb.data(), 0, nullptr))
    throw InputError(where, std::string("cannot encode the image: ") + png.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb.data(), 0, nullptr))
    throw InputError(where, std::string("cannot encode the image: ") + png.message);
  bytes.resize(size);
  writeFileAtomically(path, bytes);
}

Image8 readPng(const std::filesystem::path& path) {
  const std::string where = path.string();
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw InputError(where, std::string("cannot read the image: ") + png.message);
  png.format = PNG_FORMAT_RGB;
  Image8 image;
  image.width = int(png.width);
  image.height = int(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(where, "cannot read the image: " + message);
  }
  return image;
}

uint64_t estimatedFrameBytes(int width, int height, bool sideBySide) {
  const uint64_t pixels = uint64_t(width) * uint64_t(height);
  const uint64_t composed = sideBySide ? uint64_t(sideBySideWidth(width)) * height : pixels;
  const uint64_t linear = (sideBySide ? 2 * pixels + composed : pixels) * sizeof(Rgb);
  return linear + 2 * 3 * composed;
}

int sideBySideWidth(int width) {
  return 3 * width + 2 * kPanelGap;
}

Image composeSideBySide(const Image& a, const Image& b, float differenceScale) {
  if (a.width() != b.width() || a.height() != b.height())
    throw std::invalid_argument("composeSideBySide: images of different sizes");
  const int w = a.width();
  Image out(sideBySideWidth(w), a.height());
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < w; ++x) {
      out.at(x, y) = a.at(x, y);
      out.at(w + kPanelGap + x, y) = b.at(x, y);
      out.at(2 * (w + kPanelGap) + x, y) = differenceScale * glm::abs(a.at(x, y) - b.at(x, y));
    }
  return out;
}

}  // namespace strad

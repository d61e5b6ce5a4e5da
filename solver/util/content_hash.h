// A short fingerprint of a file's bytes, so that reports can say which scene they came from.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace strad {

// 64-bit FNV-1a, as 16 lower-case hex digits. Not cryptographic: it tells versions of a scene
// apart, it does not defend against anyone forging one.
class ContentHash {
 public:
  // The bytes, as if appended to those added before.
  void add(std::string_view bytes);
  // The bytes' length (8 bytes, little-endian), then the bytes: parts so added cannot hash
  // alike by moving bytes from one part to the next.
  void addPart(std::string_view bytes);
  std::string hex() const;

 private:
  uint64_t hash_ = 0xcbf29ce484222325ull;  // FNV-1a 64-bit offset basis
};

// The hash of `bytes` alone.
std::string fnv1a64Hex(std::string_view bytes);

}  // namespace strad

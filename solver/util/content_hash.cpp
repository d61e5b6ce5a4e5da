#include "solver/util/content_hash.h"

#include <cstdio>

namespace strad {

void ContentHash::add(std::string_view bytes) {
  for (unsigned char byte : bytes) {
    hash_ ^= byte;
    hash_ *= 0x100000001b3ull;  // FNV 64-bit prime
  }
}

void ContentHash::addPart(std::string_view bytes) {
  char length[8];
  for (int i = 0; i < 8; ++i) length[i] = char(uint64_t(bytes.size()) >> (8 * i));
  add(std::string_view(length, sizeof length));
  add(bytes);
}

std::string ContentHash::hex() const {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash_));
  return hex;
}

std::string fnv1a64Hex(std::string_view bytes) {
  ContentHash hash;
  hash.add(bytes);
  return hash.hex();
}

}  // namespace strad

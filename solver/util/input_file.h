// Reading an input file whole: a scene, an OBJ file, a report or a reference. Regular files
// only, of a bounded size, so that a FIFO is refused rather than waited on and a device
// (/dev/zero) or a huge file rather than read until memory runs out.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace strad {

// Larger inputs are mistakes: a scene or OBJ file of a gigabyte holds tens of millions of
// faces, and a reference of the default grid is a few megabytes.
inline constexpr uint64_t kMaxInputFileBytes = uint64_t(1) << 30;

// The bytes of the file at `path`. Throws InputError(path.string(), reason) when it cannot be
// opened, is not a regular file (a directory, a FIFO, a device, a socket), is larger than
// kMaxInputFileBytes or cannot be read; the reason reads after the file's name ("is a FIFO,
// not a regular file").
// `beforeReading`, when given, is called with the file's size once it is known to be a regular
// file and before anything is allocated for it, so that a caller can refuse a file too large
// for the memory cap before reading it.
std::string readInputFile(const std::filesystem::path& path,
                          const std::function<void(uint64_t)>& beforeReading = {});

}  // namespace strad

// Reads a "strad-scene/1" JSON file (SPEC section 1) into a Scene, validating everything.
#pragma once

#include <cstdint>
#include <filesystem>

#include "solver/scene/scene.h"

namespace strad {

// Throws InputError naming the file and the JSON pointer of the fault
// (where = "scenes/x.json:/objects/3/shape/vertices"). sourceFiles holds `path`, then the OBJ
// files. contentHash is fnv1a64Hex of the scene file when it reads no OBJ file, else the
// ContentHash of its bytes followed by each OBJ file's as a part (addPart), in the order read:
// every file the scene reads. Throws ResourceError when an OBJ file would reach the memory cap
// `maxMemoryBytes` (--max-memory; 0: no cap), estimated before it is read (readObjFile).
Scene loadScene(const std::filesystem::path& path, uint64_t maxMemoryBytes = 0);

// The same from JSON text already in memory; `origin` names it in errors and is the directory
// OBJ paths are relative to.
Scene parseScene(const std::string& json, const std::filesystem::path& origin,
                 uint64_t maxMemoryBytes = 0);

}  // namespace strad

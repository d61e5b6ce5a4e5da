// A Wavefront OBJ file's faces as vertex loops (SPEC section 1's "obj" shape).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "solver/util/geometry.h"
#include "solver/util/json_cursor.h"

namespace strad {

// The "v" and "f" lines of an OBJ text read strictly, since tinyobjloader reads "nan", "abc"
// and missing coordinates as 0 and wraps indices beyond 32 bits: every coordinate a finite
// number, 3 of them (or 4 with a weight, 6 with a colour), every face of 3 or more vertex
// references whose indices are integers other than 0 that fit 32 bits and whose vertex index
// names a vertex. Returns the positions in double precision (tinyobjloader keeps floats, which
// would move a mesh far from the origin by metres). Throws InputError(file:line, what).
std::vector<Vec3> readObjVertices(std::string_view text, const std::string& file);

struct ObjFile {
  std::string bytes;                     // the file as read: the scene's hash covers them
  std::vector<std::vector<Vec3>> loops;  // its faces in file order, each its vertex positions
};

// What an OBJ text's lines become: its "v" lines, its "f" lines and their vertex references.
struct ObjCounts {
  uint64_t vertices = 0, faces = 0, references = 0;
};
ObjCounts countObjLines(std::string_view text);

// The bytes reading an OBJ file of `counts` takes at its peak and the scene's faces keep,
// `textBytes` its size (estimated from measurements: 1.6 GB for 5 million triangles).
uint64_t estimatedObjBytes(const ObjCounts& counts, uint64_t textBytes);

// The OBJ file at `path` (readInputFile): tinyobjloader reads the faces, readObjVertices checks
// the text and gives the positions. Throws InputError at `at` for a file that is missing, not a
// regular file, too large, unreadable or without faces, and at file:line for a bad line.
// Throws ResourceError (enforceMemoryCap) when `heldBytes` (what the scene holds already) and
// the file's estimated bytes reach `capBytes` (0: no cap), checked before the text is read and
// again, with its lines counted, before anything is built from it; from 1 MiB on
// (kUncheckedEstimateBytes).
ObjFile readObjFile(const std::filesystem::path& path, const JsonCursor& at, uint64_t capBytes = 0,
                    uint64_t heldBytes = 0);

}  // namespace strad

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

// The OBJ file at `path` (readInputFile): tinyobjloader reads the faces, readObjVertices checks
// the text and gives the positions. Throws InputError at `at` for a file that is missing, not a
// regular file, too large, unreadable or without faces, and at file:line for a bad line.
ObjFile readObjFile(const std::filesystem::path& path, const JsonCursor& at);

}  // namespace strad

#include "solver/scene/obj_file.h"

#include <tiny_obj_loader.h>

#include <charconv>
#include <climits>
#include <cmath>
#include <sstream>

#include "solver/util/error.h"
#include "solver/util/format.h"
#include "solver/util/input_file.h"
#include "solver/util/memory_cap.h"

namespace strad {

namespace {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

// The blank-separated words of a line.
std::vector<std::string_view> wordsOf(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Reads an OBJ text line by line, as tinyobjloader splits it, checking what it reads.
class ObjScanner {
 public:
  explicit ObjScanner(const std::string& file) : file_(file) {}

  void scanLine(std::string_view line, int number) {
    line_ = number;
    const std::vector<std::string_view> words = wordsOf(line);
    if (words.empty()) return;
    if (words[0] == "v") scanVertex(words);
    if (words[0] == "f") scanFace(words);
  }

  std::vector<Vec3> finish() const {
    if (largestIndex_ > vertices_.size())
      throw InputError(file_ + ":" + std::to_string(largestIndexLine_),
                       "vertex " + std::to_string(largestIndex_) +
                           " does not exist (the file has " + std::to_string(vertices_.size()) +
                           ")");
    return vertices_;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line_), what);
  }

  double coordinate(std::string_view word) const {
    if (word.starts_with('+')) word.remove_prefix(1);  // from_chars takes no '+'
    double x = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), x);
    if (error == std::errc::result_out_of_range)
      fail("coordinate " + inQuotes(word) + " is out of range");
    if (error != std::errc() || end != word.data() + word.size())
      fail("coordinate " + inQuotes(word) + " is not a number");
    if (!std::isfinite(x)) fail("coordinate " + inQuotes(word) + " is not a finite number");
    return x;
  }

  void scanVertex(const std::vector<std::string_view>& words) {
    const size_t numbers = words.size() - 1;
    if (numbers != 3 && numbers != 4 && numbers != 6)
      fail("a vertex needs 3 coordinates (4 with a weight, 6 with a colour), found " +
           std::to_string(numbers));
    std::vector<double> values;
    for (size_t i = 1; i < words.size(); ++i) values.push_back(coordinate(words[i]));
    vertices_.emplace_back(values[0], values[1], values[2]);
  }

  [[noreturn]] void failReference(std::string_view reference) const {
    fail(inQuotes(reference) +
         " is not a vertex reference (v, v/t, v//n or v/t/n, the indices integers other than 0)");
  }

  // One index of a vertex reference: an integer other than 0 that fits tinyobjloader's int.
  long long index(std::string_view text, std::string_view reference) const {
    long long i = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), i);
    if (error == std::errc::result_out_of_range ||
        (error == std::errc() && (i > INT_MAX || i < -INT_MAX)))
      fail("index " + std::string(text) + " in " + inQuotes(reference) + " does not fit 32 bits");
    if (error != std::errc() || end != text.data() + text.size() || i == 0)
      failReference(reference);
    return i;
  }

  void scanFace(const std::vector<std::string_view>& words) {
    if (words.size() < 4)
      fail("a face needs at least 3 vertices, found " + std::to_string(words.size() - 1));
    for (size_t w = 1; w < words.size(); ++w) {
      const std::string_view reference = words[w];
      // v, v/t, v//n or v/t/n: the vertex index first, then at most two more, t possibly empty.
      std::vector<std::string_view> parts;
      for (size_t start = 0;;) {
        const size_t slash = reference.find('/', start);
        parts.push_back(reference.substr(start, slash - start));
        if (slash == std::string_view::npos) break;
        start = slash + 1;
      }
      if (parts.size() > 3 || (parts.size() > 1 && parts.back().empty())) failReference(reference);
      for (size_t p = 0; p < parts.size(); ++p)
        if (p != 1 || !parts[p].empty()) index(parts[p], reference);
      checkVertexIndex(index(parts[0], reference), reference);
    }
  }

  // Negative indices count back from the vertices read so far; positive ones may name a vertex
  // that comes later in the file, so they are checked at the end.
  void checkVertexIndex(long long i, std::string_view reference) {
    if (i < 0 && -i > static_cast<long long>(vertices_.size()))
      fail(inQuotes(reference) + " counts back past the first vertex (" +
           std::to_string(vertices_.size()) + " so far)");
    if (i > 0 && static_cast<size_t>(i) > largestIndex_) {
      largestIndex_ = static_cast<size_t>(i);
      largestIndexLine_ = line_;
    }
  }

  const std::string& file_;
  int line_ = 0;
  std::vector<Vec3> vertices_;
  size_t largestIndex_ = 0;
  int largestIndexLine_ = 0;
};

// Per vertex, vertex reference and face: the scanner's double-precision position and
// tinyobjloader's floats and weight; its index and the loop's position; its face counts, the
// loop and the scene's Face, each with room for a vector's growth.
constexpr uint64_t kBytesPerVertex = 64, kBytesPerReference = 48, kBytesPerFace = 160;

// The text twice: as read, and the stream tinyobjloader reads it from.
uint64_t textCopiesBytes(uint64_t textBytes) {
  return 2 * textBytes;
}

// enforceMemoryCap from kUncheckedEstimateBytes on.
void checkObjBytes(uint64_t capBytes, uint64_t bytes, const std::string& what) {
  if (bytes >= kUncheckedEstimateBytes) enforceMemoryCap(capBytes, bytes, what);
}

}  // namespace

ObjCounts countObjLines(std::string_view text) {
  ObjCounts counts;
  for (size_t start = 0; start <= text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const std::vector<std::string_view> words = wordsOf(text.substr(start, end - start));
    if (!words.empty() && words[0] == "v") ++counts.vertices;
    if (!words.empty() && words[0] == "f") ++counts.faces, counts.references += words.size() - 1;
    start = end + 1;
  }
  return counts;
}

uint64_t estimatedObjBytes(const ObjCounts& counts, uint64_t textBytes) {
  return textCopiesBytes(textBytes) + counts.vertices * kBytesPerVertex +
         counts.references * kBytesPerReference + counts.faces * kBytesPerFace;
}

std::vector<Vec3> readObjVertices(std::string_view text, const std::string& file) {
  ObjScanner scanner(file);
  int number = 1;
  for (size_t start = 0; start <= text.size(); ++number) {
    const size_t end = std::min(text.find('\n', start), text.size());
    scanner.scanLine(text.substr(start, end - start), number);
    start = end + 1;
  }
  return scanner.finish();
}

ObjFile readObjFile(const std::filesystem::path& path, const JsonCursor& at, uint64_t capBytes,
                    uint64_t heldBytes) {
  const std::string name = inQuotes(path.string());
  ObjFile obj;
  try {
    obj.bytes = readInputFile(path, [&](uint64_t size) {
      checkObjBytes(capBytes, heldBytes + textCopiesBytes(size),
                    "OBJ file " + name + " of " + formatBytes(size) + " (estimated)");
    });
  } catch (const InputError& e) {
    at.fail("OBJ file " + name + " " + e.what());
  }
  const ObjCounts counts = countObjLines(obj.bytes);
  checkObjBytes(capBytes, heldBytes + estimatedObjBytes(counts, obj.bytes.size()),
                "OBJ file " + name + " of " + std::to_string(counts.faces) + " faces and " +
                    std::to_string(counts.vertices) + " vertices (estimated)");
  const std::vector<Vec3> vertices = readObjVertices(obj.bytes, path.string());

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  std::istringstream input(obj.bytes);
  // No material reader: strad's materials come from the scene, and "mtllib" lines are ignored.
  // No triangulation: quads stay quads, and larger polygons are checked before being fanned.
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &input, nullptr,
                        /*triangulate=*/false, /*default_vcols_fallback=*/false))
    at.fail("cannot parse OBJ file " + name + ": " + error);
  if (attrib.vertices.size() != 3 * vertices.size())
    at.fail("OBJ file " + name + ": tinyobjloader read " +
            std::to_string(attrib.vertices.size() / 3) + " vertices where there are " +
            std::to_string(vertices.size()));

  for (const tinyobj::shape_t& shape : shapes) {
    const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
    std::size_t next = 0;
    for (unsigned char faceSize : shape.mesh.num_face_vertices) {
      const std::string face = name + " face " + std::to_string(obj.loops.size() + 1);
      if (next + faceSize > indices.size()) at.fail(face + " has inconsistent vertex indices");
      std::vector<Vec3> loop;
      for (std::size_t k = next; k < next + faceSize; ++k) {
        const int v = indices[k].vertex_index;
        if (v < 0 || std::size_t(v) >= vertices.size())
          at.fail(face + " refers to a vertex that does not exist");
        loop.push_back(vertices[size_t(v)]);
      }
      next += faceSize;
      obj.loops.push_back(std::move(loop));
    }
    // tinyobjloader counts a face's vertices in 8 bits; a larger face leaves indices unused.
    if (next != indices.size()) at.fail(name + " has a face of more than 255 vertices");
  }
  if (obj.loops.empty()) at.fail("OBJ file " + name + " has no faces");
  return obj;
}

}  // namespace strad

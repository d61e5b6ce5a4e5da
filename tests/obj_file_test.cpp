// The strict reading of OBJ "v" and "f" lines (SPEC section 1, "obj" shapes): what
// tinyobjloader would read as 0 or wrap round is an error at file:line.

#include "solver/scene/obj_file.h"

#include <catch2/catch.hpp>
#include <string>

#include "solver/scene/scene_loader.h"
#include "solver/util/error.h"
#include "tests/support.h"

using namespace strad;

namespace {

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

// "where: what" of the InputError the text raises, or "(no error)".
std::string errorOf(const std::string& text) {
  try {
    readObjVertices(text, "m.obj");
  } catch (const InputError& e) {
    return e.where() + ": " + e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("bad OBJ numbers and indices are errors at their line", "[scene][obj]") {
  const std::pair<std::string, std::string> cases[] = {
      {"v 0 0 nan\n", "m.obj:1: coordinate \"nan\" is not a finite number"},
      {"v 0 0 0\nv 0 0 inf\n", "m.obj:2: coordinate \"inf\" is not a finite number"},
      {"v 0 0 abc\n", "m.obj:1: coordinate \"abc\" is not a number"},
      {"v 0 0 1.5.2\n", "m.obj:1: coordinate \"1.5.2\" is not a number"},
      {"v 0 0 1e999\n", "m.obj:1: coordinate \"1e999\" is out of range"},
      {"v 0 0\n",
       "m.obj:1: a vertex needs 3 coordinates (4 with a weight, 6 with a colour), found 2"},
      {"v 0 0 0 1 1\n",
       "m.obj:1: a vertex needs 3 coordinates (4 with a weight, 6 with a colour), found 5"},
      {kTriangle + "f 1 2 4294967299\n",
       "m.obj:4: index 4294967299 in \"4294967299\" does not fit 32 bits"},
      {kTriangle + "f 1 2 3/-99999999999\n",
       "m.obj:4: index -99999999999 in \"3/-99999999999\" does not fit 32 bits"},
      {kTriangle + "f 1 2 9\n", "m.obj:4: vertex 9 does not exist (the file has 3)"},
      {kTriangle + "f 1 2 -4\n", "m.obj:4: \"-4\" counts back past the first vertex (3 so far)"},
      {kTriangle + "f 1 2 0\n",
       "m.obj:4: \"0\" is not a vertex reference (v, v/t, v//n or v/t/n, the indices integers "
       "other than 0)"},
      {kTriangle + "f 1 2 3x\n",
       "m.obj:4: \"3x\" is not a vertex reference (v, v/t, v//n or v/t/n, the indices integers "
       "other than 0)"},
      {kTriangle + "f 1 2/a 3\n",
       "m.obj:4: \"2/a\" is not a vertex reference (v, v/t, v//n or v/t/n, the indices integers "
       "other than 0)"},
      {kTriangle + "f 1 2 3/1/\n",
       "m.obj:4: \"3/1/\" is not a vertex reference (v, v/t, v//n or v/t/n, the indices integers "
       "other than 0)"},
      {kTriangle + "f 1 2 3/1/1/1\n",
       "m.obj:4: \"3/1/1/1\" is not a vertex reference (v, v/t, v//n or v/t/n, the indices "
       "integers other than 0)"},
      {kTriangle + "f 1 2\n", "m.obj:4: a face needs at least 3 vertices, found 2"},
  };
  for (const auto& [text, error] : cases) {
    INFO(text);
    CHECK(errorOf(text) == error);
  }
}

TEST_CASE("good OBJ lines read as written, in double precision", "[scene][obj]") {
  const std::string text =
      "# comment\r\n"
      "o mesh\r\n"
      "v 10000000.3 -2.5e-3 +1\r\n"
      "v 1 0 0 1\n"              // a weight
      "\tv 0 1 0 0.5 0.5 0.5\n"  // a colour, after a tab
      "vt 0 0\nvn 0 0 1\n"
      "f 1 2 3\n"
      "f 1/1 -2/1 -1/1\n"
      "f 1//1 2//1 3//1\n"
      "f 1/1/1 2/1/1 4/1/1\n"  // vertex 4 comes later
      "v 1 1 0";               // no newline at the end
  const std::vector<Vec3> vertices = readObjVertices(text, "m.obj");
  REQUIRE(vertices.size() == 4);
  // A float would hold 10000000 (its spacing there is 1): the vertex keeps its 0.3.
  CHECK(vertices[0].x == 10000000.3);
  CHECK(vertices[0].y == -2.5e-3);
  CHECK(vertices[0].z == 1.0);
  CHECK(vertices[2] == Vec3(0, 1, 0));
  CHECK(vertices[3] == Vec3(1, 1, 0));
}

TEST_CASE("a scene's OBJ with an index beyond 32 bits is an error at its line", "[scene][obj]") {
  const test::TempDir dir;
  test::writeFile(dir / "m.obj", kTriangle + "v 1 1 0\nf 1 2 4294967299\n");
  test::writeFile(dir / "s.json", R"({"format": "strad-scene/1",
    "materials": {"m": {"reflectance": [0.5, 0.5, 0.5]}},
    "objects": [{"name": "mesh", "material": "m", "shape": {"type": "obj", "path": "m.obj"}}]})");
  try {
    loadScene(dir / "s.json");
    FAIL("the index 4294967299 was read (tinyobjloader wraps it round to vertex 3)");
  } catch (const InputError& e) {
    CHECK(e.where() == (dir / "m.obj").string() + ":5");
  }
}

TEST_CASE("an OBJ text's vertices, faces and vertex references are counted before reading",
          "[scene][obj][memory]") {
  const ObjCounts counts =
      countObjLines(kTriangle + "f 1 2 3\n  f 1/1 2/2 3/3 1\n# f 1 2 3\nvn 0 0 1\nvertex\n");
  CHECK(counts.vertices == 3);
  CHECK(counts.faces == 2);
  CHECK(counts.references == 7);
  // 2 copies of the text, 64 bytes a vertex, 48 a reference, 160 a face.
  CHECK(estimatedObjBytes(counts, 100) == 200 + 3 * 64 + 7 * 48 + 2 * 160);
}

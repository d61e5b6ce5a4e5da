#include "solver/scene/scene_loader.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "solver/util/content_hash.h"
#include "solver/util/error.h"
#include "tests/support.h"

using nlohmann::json;
using namespace strad;

namespace {

const std::filesystem::path kDataDir =
    std::filesystem::path(STRAD_SOURCE_DIR) / "tests/data/loader";

// A small valid scene: an inward box room with a red -x wall, a lamp quad facing down and a
// moving triangle.
json goodScene() {
  return json::parse(R"({
    "format": "strad-scene/1",
    "name": "good",
    "animation": { "duration": 2.0, "frames": 4 },
    "materials": {
      "wall": { "reflectance": [0.5, 0.5, 0.5] },
      "red": { "reflectance": [0.6, 0.1, 0.1] },
      "lamp": { "reflectance": [0, 0, 0], "emission": [10, 10, 10] }
    },
    "objects": [
      { "name": "room", "material": "wall",
        "shape": { "type": "box", "min": [0, 0, 0], "max": [2, 3, 4], "facing": "inward",
                   "face_materials": { "-x": "red" } } },
      { "name": "lamp", "material": "lamp",
        "shape": { "type": "quad",
                   "vertices": [[0.5, 2.9, 0.5], [1.5, 2.9, 0.5], [1.5, 2.9, 1.5], [0.5, 2.9, 1.5]] } },
      { "name": "tri", "material": "wall",
        "shape": { "type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]] },
        "motion": { "keyframes": [
          { "time": 0, "translate": [1, 0, 1] },
          { "time": 2, "translate": [1, 0, 2], "rotate": { "axis": [0, 2, 0], "degrees": 90 } } ] } }
    ],
    "camera": { "position": [1, 1.5, 0.1], "look_at": [1, 1.5, 4], "fov_degrees": 50 }
  })");
}

Scene parse(const json& j, const std::filesystem::path& origin = "t.json") {
  return parseScene(j.dump(), origin);
}

// The where() of the InputError the text raises, or "(no error)".
std::string whereOfText(const std::string& text, const std::filesystem::path& origin = "t.json") {
  try {
    parseScene(text, origin);
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).size() > 0);
    return e.where();
  }
  return "(no error)";
}

std::string whereOf(const json& j) {
  return whereOfText(j.dump());
}

// The what() of the InputError the text raises, or "(no error)".
std::string messageOfText(const std::string& text) {
  try {
    parseScene(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// An OBJ object at index 3 of the good scene, read relative to the fixture directory.
std::string whereOfObj(const std::string& path) {
  json j = goodScene();
  j["objects"].push_back(
      {{"name", "mesh"}, {"material", "wall"}, {"shape", {{"type", "obj"}, {"path", path}}}});
  return whereOfText(j.dump(), kDataDir / "t.json");
}

Polygon polygonOf(const Face& face) {
  Polygon p;
  p.count = face.vertexCount;
  for (int i = 0; i < face.vertexCount; ++i) p.vertices[i] = face.local[i];
  return p;
}

bool near(const Vec3& a, const Vec3& b, double tolerance = 1e-12) {
  return glm::length(a - b) <= tolerance;
}

bool hasVertex(const Face& face, const Vec3& v) {
  for (int i = 0; i < face.vertexCount; ++i)
    if (near(face.local[i], v)) return true;
  return false;
}

json quadScene(const json& vertices) {
  json j = goodScene();
  j["objects"][1]["shape"]["vertices"] = vertices;
  return j;
}

}  // namespace

TEST_CASE("a good scene parses with the expected counts, areas and normals", "[scene]") {
  const Scene scene = parse(goodScene());
  CHECK(scene.name == "good");
  CHECK(scene.animation.frames == 4);
  CHECK(scene.animation.duration == 2.0);
  REQUIRE(scene.materials.size() == 3);
  REQUIRE(scene.objects.size() == 3);
  REQUIRE(scene.faces.size() == 6 + 1 + 1);
  CHECK(scene.objects[0].name == "room");
  CHECK(scene.objects[0].firstFace == 0);
  CHECK(scene.objects[0].faceCount == 6);
  CHECK(scene.objects[1].firstFace == 6);
  CHECK(scene.objects[1].faceCount == 1);
  CHECK(scene.objects[2].firstFace == 7);
  CHECK(scene.objects[2].faceCount == 1);
  for (uint32_t o = 0; o < scene.objects.size(); ++o)
    for (uint32_t f = 0; f < scene.objects[o].faceCount; ++f)
      CHECK(scene.faces[scene.objects[o].firstFace + f].object == o);

  const Polygon lamp = polygonOf(scene.faces[6]);
  CHECK(lamp.count == 4);
  CHECK(lamp.area() == Approx(1.0));
  CHECK(near(lamp.normal(), Vec3(0, -1, 0)));
  CHECK(scene.materialOf(6).name == "lamp");
  CHECK(scene.materialOf(6).emits());
  CHECK(scene.materialOf(6).emission == glm::dvec3(10.0));

  const Polygon tri = polygonOf(scene.faces[7]);
  CHECK(tri.count == 3);
  CHECK(tri.area() == Approx(0.5));
  CHECK(near(tri.normal(), Vec3(0, 0, 1)));
  CHECK(scene.materialOf(7).reflectance == glm::dvec3(0.5));
  CHECK_FALSE(scene.materialOf(7).emits());
  CHECK(scene.objects[0].motion.isStatic());
  CHECK_FALSE(scene.objects[2].motion.isStatic());

  double boxArea = 0.0;
  for (int f = 0; f < 6; ++f) boxArea += polygonOf(scene.faces[f]).area();
  CHECK(boxArea == Approx(2 * (2 * 3 + 3 * 4 + 2 * 4)));

  REQUIRE(scene.camera.has_value());
  CHECK(scene.camera->position == Vec3(1, 1.5, 0.1));
  CHECK(scene.camera->lookAt == Vec3(1, 1.5, 4));
  CHECK(scene.camera->up == Vec3(0, 1, 0));
  CHECK(scene.camera->fovDegrees == 50.0);
  CHECK(scene.contentHash == fnv1a64Hex(goodScene().dump()));
}

TEST_CASE("a scene without animation is one frame at t = 0", "[scene]") {
  json j = goodScene();
  j.erase("animation");
  j.erase("camera");
  const Scene scene = parse(j);
  CHECK(scene.animation.frames == 1);
  CHECK(scene.animation.duration == 0.0);
  CHECK(scene.animation.frameTime(0) == 0.0);
  CHECK_FALSE(scene.camera.has_value());
}

TEST_CASE("box faces point out of an outward box and into an inward one", "[scene]") {
  for (const std::string facing : {"outward", "inward", ""}) {
    json j = goodScene();
    if (facing.empty())
      j["objects"][0]["shape"].erase("facing");  // outward is the default
    else
      j["objects"][0]["shape"]["facing"] = facing;
    const Scene scene = parse(j);
    const double sign = facing == "inward" ? -1.0 : 1.0;
    const Vec3 center(1.0, 1.5, 2.0);
    const Vec3 axes[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    const double areas[6] = {12, 12, 8, 8, 6, 6};
    for (int f = 0; f < 6; ++f) {
      const Polygon p = polygonOf(scene.faces[f]);
      INFO("facing " << facing << ", face " << f);
      CHECK(p.count == 4);
      CHECK(p.area() == Approx(areas[f]));
      // Ground truth independent of the face tables: the outward normal of a box face points
      // from the box's centre to the face's centre.
      const Vec3 outward = glm::normalize(p.centroid() - center);
      CHECK(near(outward, axes[f]));
      CHECK(near(p.normal(), sign * outward));
    }
    // face_materials names the -x face only.
    CHECK(scene.materialOf(0).name == "red");
    for (int f = 1; f < 6; ++f) CHECK(scene.materialOf(f).name == "wall");
  }
}

TEST_CASE("face_materials may cover every face of a box without a material", "[scene]") {
  json j = goodScene();
  j["objects"][0].erase("material");
  j["objects"][0]["shape"]["face_materials"] = {{"-x", "red"},  {"+x", "red"},  {"-y", "wall"},
                                                {"+y", "wall"}, {"-z", "lamp"}, {"+z", "wall"}};
  const Scene scene = parse(j);
  CHECK(scene.materialOf(1).name == "red");
  CHECK(scene.materialOf(4).name == "lamp");
  j["objects"][0]["shape"]["face_materials"].erase("+z");
  CHECK(whereOf(j) == "t.json:/objects/0/material");
}

TEST_CASE("a non-planar quad splits into two triangles along its shorter diagonal", "[scene]") {
  SECTION("diagonal 1-3 shorter") {
    const Vec3 v[4] = {{0, 0, 0}, {3, 0, 0}, {3, 1, 0.3}, {0, 1, 0}};
    const Scene scene = parse(quadScene({{0, 0, 0}, {3, 0, 0}, {3, 1, 0.3}, {0, 1, 0}}));
    REQUIRE(scene.objects[1].faceCount == 2);
    REQUIRE(scene.faces.size() == 9);
    for (int f = 6; f < 8; ++f) {
      CHECK(scene.faces[f].vertexCount == 3);
      CHECK(hasVertex(scene.faces[f], v[1]));
      CHECK(hasVertex(scene.faces[f], v[3]));
      CHECK(polygonOf(scene.faces[f]).normal().z > 0.0);  // orientation kept
      CHECK(scene.faces[f].object == 1);
    }
    CHECK(hasVertex(scene.faces[6], v[2]) != hasVertex(scene.faces[7], v[2]));
    // Area of each triangle by hand: (1,2,3) and (1,3,0).
    const double expected = 0.5 * glm::length(glm::cross(v[2] - v[1], v[3] - v[1])) +
                            0.5 * glm::length(glm::cross(v[3] - v[1], v[0] - v[1]));
    CHECK(polygonOf(scene.faces[6]).area() + polygonOf(scene.faces[7]).area() == Approx(expected));
    CHECK(scene.objects[2].firstFace == 8);
  }
  SECTION("diagonal 0-2 shorter") {
    const Vec3 v[4] = {{0, 0, 0}, {3, 0, 0.3}, {3, 1, 0}, {0, 1, 0}};
    const Scene scene = parse(quadScene({{0, 0, 0}, {3, 0, 0.3}, {3, 1, 0}, {0, 1, 0}}));
    REQUIRE(scene.objects[1].faceCount == 2);
    for (int f = 6; f < 8; ++f) {
      CHECK(scene.faces[f].vertexCount == 3);
      CHECK(hasVertex(scene.faces[f], v[0]));
      CHECK(hasVertex(scene.faces[f], v[2]));
      CHECK(polygonOf(scene.faces[f]).normal().z > 0.0);
    }
  }
  SECTION("a quad off its plane by less than 1e-6 of its diagonal stays a quad") {
    const Scene scene = parse(quadScene({{0, 0, 0}, {3, 0, 0}, {3, 1, 1e-7}, {0, 1, 0}}));
    CHECK(scene.objects[1].faceCount == 1);
    CHECK(scene.faces[6].vertexCount == 4);
  }
}

TEST_CASE("OBJ faces load as quads, triangles and fans, relative to the scene", "[scene]") {
  const Scene scene = loadScene(kDataDir / "scene.json");
  CHECK(scene.name == "loader-fixture");
  REQUIRE(scene.objects.size() == 1);
  REQUIRE(scene.faces.size() == 1 + 1 + 4);  // square, triangle, hexagon fanned into 4
  CHECK(scene.objects[0].faceCount == 6);
  CHECK(scene.faces[0].vertexCount == 4);
  CHECK(polygonOf(scene.faces[0]).area() == Approx(1.0));
  CHECK(near(polygonOf(scene.faces[0]).normal(), Vec3(0, 0, 1)));
  CHECK(scene.faces[1].vertexCount == 3);
  CHECK(polygonOf(scene.faces[1]).area() == Approx(1.0));
  double hexagon = 0.0;
  for (int f = 2; f < 6; ++f) {
    CHECK(scene.faces[f].vertexCount == 3);
    CHECK(near(polygonOf(scene.faces[f]).normal(), Vec3(0, 0, 1), 1e-6));
    hexagon += polygonOf(scene.faces[f]).area();
  }
  CHECK(hexagon == Approx(3.0 * std::sqrt(3.0) / 2.0).epsilon(1e-6));  // OBJ reads floats

  // The scene file's bytes, then the OBJ file's as a part (its length first).
  ContentHash hash;
  hash.add(test::readFile(kDataDir / "scene.json"));
  hash.addPart(test::readFile(kDataDir / "shapes.obj"));
  CHECK(scene.contentHash == hash.hex());
}

TEST_CASE("contentHash is 64-bit FNV-1a", "[scene]") {
  // Reference values from the FNV authors' test suite.
  CHECK(fnv1a64Hex("") == "cbf29ce484222325");
  CHECK(fnv1a64Hex("a") == "af63dc4c8601ec8c");
  CHECK(fnv1a64Hex("foobar") == "85944171f73967e8");
  // Added in steps, the same as at once; a part is its length in 8 bytes, then its bytes.
  ContentHash hash;
  hash.add("foo");
  hash.add("bar");
  CHECK(hash.hex() == "85944171f73967e8");
  hash.addPart("ab");
  CHECK(hash.hex() == fnv1a64Hex(std::string("foobar") + std::string("\x02\0\0\0\0\0\0\0ab", 10)));
}

TEST_CASE("scene files that cannot be read are input errors", "[scene]") {
  auto whereOfFile = [](const std::filesystem::path& path) -> std::string {
    try {
      loadScene(path);
    } catch (const InputError& e) {
      return e.where();
    }
    return "(no error)";
  };
  CHECK(whereOfFile(kDataDir / "missing.json") == (kDataDir / "missing.json").string());
  CHECK(whereOfFile(kDataDir) == kDataDir.string());
  CHECK(whereOfFile("-") == "-");  // stdin is not read: the scene's path places its OBJ files
}

TEST_CASE("bad OBJ shapes are input errors at the shape's path", "[scene]") {
  const std::string at = (kDataDir / "t.json").string() + ":/objects/3/shape/path";
  CHECK(whereOfObj("shapes.obj") == "(no error)");
  CHECK(whereOfObj("missing.obj") == at);
  CHECK(whereOfObj(".") == at);  // a directory: unreadable as a file
  CHECK(whereOfObj("collinear.obj") == at);
  CHECK(whereOfObj("bad_index.obj") == (kDataDir / "bad_index.obj").string() + ":5");
  CHECK(whereOfObj("no_faces.obj") == at);
  CHECK(whereOfObj("scene.json") == at);  // not an OBJ: no faces
}

TEST_CASE("every bad input is an InputError naming its JSON pointer", "[scene]") {
  CHECK(whereOf(goodScene()) == "(no error)");

  SECTION("text that is not a JSON object") {
    CHECK(whereOfText("{ \"format\": ") == "t.json:/format");
    CHECK(whereOfText("") == "t.json");
    CHECK(whereOfText("[1, 2]") == "t.json");
    CHECK(whereOfText("\"strad-scene/1\"") == "t.json");
  }
  SECTION("numbers that overflow to infinity") {
    std::string text = goodScene().dump();
    const std::string duration = "\"duration\":2.0";
    REQUIRE(text.find(duration) != std::string::npos);
    text.replace(text.find(duration), duration.size(), "\"duration\":1e400");
    CHECK(whereOfText(text) == "t.json:/animation/duration");
    CHECK(whereOfText("{\"format\": NaN}") == "t.json:/format");
    CHECK(whereOfText("{\"a\": [[1, 2], [3, -Infinity]]}") == "t.json:/a/1/1");
    CHECK(whereOfText("{\"a\": {\"b\": [1e400]}}") == "t.json:/a/b/0");
  }
  SECTION("format") {
    json j = goodScene();
    j.erase("format");
    CHECK(whereOf(j) == "t.json:/format");
    j["format"] = "strad-scene/2";
    CHECK(whereOf(j) == "t.json:/format");
    j["format"] = 1;
    CHECK(whereOf(j) == "t.json:/format");
  }
  SECTION("unknown keys") {
    json j = goodScene();
    j["objects"][0]["colour"] = "red";
    CHECK(whereOf(j) == "t.json:/objects/0/colour");
    j = goodScene();
    j["objects"][1]["shape"]["facing"] = "inward";  // box-only key on a quad
    CHECK(whereOf(j) == "t.json:/objects/1/shape/facing");
    j = goodScene();
    j["comment"] = "comments are allowed anywhere";
    CHECK(whereOf(j) == "(no error)");
  }
  SECTION("unknown shape type") {
    json j = goodScene();
    j["objects"][1]["shape"]["type"] = "sphere";
    CHECK(whereOf(j) == "t.json:/objects/1/shape/type");
  }
  SECTION("undefined material") {
    json j = goodScene();
    j["objects"][1]["material"] = "gold";
    CHECK(whereOf(j) == "t.json:/objects/1/material");
    j = goodScene();
    j["objects"][0]["shape"]["face_materials"]["+y"] = "gold";
    CHECK(whereOf(j) == "t.json:/objects/0/shape/face_materials/+y");
  }
  SECTION("degenerate faces") {
    const std::string at = "t.json:/objects/1/shape/vertices";
    CHECK(whereOf(quadScene({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}})) == at);
    CHECK(whereOf(quadScene({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}})) == at);  // repeated
    CHECK(whereOf(quadScene({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}})) == at);  // collinear
    CHECK(whereOf(quadScene({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}})) == at);  // a line
    json j = goodScene();
    j["objects"][2]["shape"]["vertices"] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    CHECK(whereOf(j) == "t.json:/objects/2/shape/vertices");
    j["objects"][2]["shape"]["vertices"] = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
    CHECK(whereOf(j) == "t.json:/objects/2/shape/vertices");
  }
  SECTION("non-convex quads") {
    const std::string at = "t.json:/objects/1/shape/vertices";
    CHECK(whereOf(quadScene({{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}})) == at);  // dart
    CHECK(whereOf(quadScene({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}})) == at);      // bow tie
  }
  SECTION("wrong number of vertices") {
    CHECK(whereOf(quadScene({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})) ==
          "t.json:/objects/1/shape/vertices");
    json j = goodScene();
    j["objects"][2]["shape"]["vertices"].push_back({0, 0, 5});
    CHECK(whereOf(j) == "t.json:/objects/2/shape/vertices");
    CHECK(whereOf(quadScene({{0, 0, 0}, {1, 0, 0}, {1, 1}, {0, 1, 0}})) ==
          "t.json:/objects/1/shape/vertices/2");
  }
  SECTION("reflectance outside [0, 1) and negative emission") {
    json j = goodScene();
    j["materials"]["wall"]["reflectance"] = {0.5, 1.0, 0.5};
    CHECK(whereOf(j) == "t.json:/materials/wall/reflectance");
    j["materials"]["wall"]["reflectance"] = {0.5, -0.1, 0.5};
    CHECK(whereOf(j) == "t.json:/materials/wall/reflectance");
    j = goodScene();
    j["materials"]["lamp"]["emission"] = {1, 1, -1};
    CHECK(whereOf(j) == "t.json:/materials/lamp/emission");
    j = goodScene();
    j["materials"]["a/b~c"] = {{"reflectance", {2, 0, 0}}};  // RFC 6901 escapes
    CHECK(whereOf(j) == "t.json:/materials/a~1b~0c/reflectance");
  }
  SECTION("colours of two or four components") {
    json j = goodScene();
    j["materials"]["wall"]["reflectance"] = {0.5, 0.5};
    CHECK(whereOf(j) == "t.json:/materials/wall/reflectance");
    CHECK(messageOfText(j.dump()) == "expected 3 components (r, g, b), found 2");
    j = goodScene();
    j["materials"]["lamp"]["emission"] = {1, 1, 1, 1};
    CHECK(whereOf(j) == "t.json:/materials/lamp/emission");
    CHECK(messageOfText(j.dump()) == "expected 3 components (r, g, b), found 4");
  }
  SECTION("a key given twice, whichever value was meant") {
    std::string text = goodScene().dump();
    const std::string wall = "\"wall\":{\"reflectance\":[0.5,0.5,0.5]}";
    REQUIRE(text.find(wall) != std::string::npos);
    text.replace(text.find(wall), wall.size(),
                 "\"wall\":{\"reflectance\":[0.5,0.5,0.5],\"reflectance\":[0.1,0.1,0.1]}");
    CHECK(whereOfText(text) == "t.json:/materials/wall/reflectance");
    CHECK(messageOfText(text) == "duplicate key \"reflectance\"");
    const std::string top = "{\"format\":\"strad-scene/1\",";
    CHECK(whereOfText(top + "\"format\":\"strad-scene/1\"}") == "t.json:/format");
  }
  SECTION("radiosity beyond what single precision holds") {
    json j = goodScene();
    j["materials"]["lamp"]["emission"] = {1e39, 1, 1};
    CHECK(whereOf(j) == "t.json:/materials/lamp/emission");
    CHECK(messageOfText(j.dump()) ==
          "emission 1e+39 with reflectance 0.6 (material \"red\") allows radiosity up to E / (1 "
          "- rho) = 2.5e+39 W/m^2, above the 1e+30 the single-precision solver holds");
    j["materials"]["lamp"]["emission"] = {1e37, 1e37, 1e37};
    j["materials"]["wall"]["reflectance"] = {0.99, 0.99, 0.99};
    CHECK(whereOf(j) == "t.json:/materials/lamp/emission");
    // At the limit, E / (1 - rho) = 1e30 exactly, it is accepted (the analytic furnace solves it).
    json furnace = json::parse(test::readFile(test::sceneFile("analytic/furnace-largest.json")));
    CHECK(whereOf(furnace) == "(no error)");
    furnace["materials"]["furnace"]["emission"] = {5.0001e29, 0, 0};
    CHECK(whereOf(furnace) == "t.json:/materials/furnace/emission");
  }
  SECTION("keyframe times out of order, or equal") {
    json j = goodScene();
    j["objects"][2]["motion"]["keyframes"][1]["time"] = -1;
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/1/time");
    j["objects"][2]["motion"]["keyframes"][1]["time"] = 0;
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/1/time");
  }
  SECTION("a turn of 180 degrees or more between keyframes") {
    json j = goodScene();
    j["objects"][2]["motion"]["keyframes"][1]["rotate"]["degrees"] = 180;
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/1/rotate");
    j["objects"][2]["motion"]["keyframes"][1]["rotate"]["degrees"] = -270;
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/1/rotate");
    j["objects"][2]["motion"]["keyframes"][1]["rotate"]["degrees"] = 179;
    CHECK(whereOf(j) == "(no error)");
  }
  SECTION("rotation axis of zero length") {
    json j = goodScene();
    j["objects"][2]["motion"]["keyframes"][1]["rotate"]["axis"] = {0, 0, 0};
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/1/rotate/axis");
    j["objects"][2]["motion"]["keyframes"][1]["rotate"]["axis"] = {0, 1e-300, 0};
    CHECK(whereOf(j) == "(no error)");  // tiny is not zero
  }
  SECTION("frames and duration") {
    json j = goodScene();
    j["animation"]["frames"] = 0;
    CHECK(whereOf(j) == "t.json:/animation/frames");
    j["animation"]["frames"] = 2.5;
    CHECK(whereOf(j) == "t.json:/animation/frames");
    j["animation"]["frames"] = 1e12;
    CHECK(whereOf(j) == "t.json:/animation/frames");
    j = goodScene();
    j["animation"]["duration"] = -1;
    CHECK(whereOf(j) == "t.json:/animation/duration");
    j["animation"]["duration"] = 0;
    CHECK(whereOf(j) == "t.json:/animation/duration");  // 4 frames need time to pass
    j["animation"]["frames"] = 1;
    CHECK(whereOf(j) == "(no error)");
  }
  SECTION("boxes") {
    json j = goodScene();
    j["objects"][0]["shape"]["max"] = {2, 0, 4};
    CHECK(whereOf(j) == "t.json:/objects/0/shape/max");
    j["objects"][0]["shape"]["max"] = {2, -1, 4};
    CHECK(whereOf(j) == "t.json:/objects/0/shape/max");
    j = goodScene();
    j["objects"][0]["shape"]["facing"] = "inside";
    CHECK(whereOf(j) == "t.json:/objects/0/shape/facing");
    j = goodScene();
    j["objects"][0]["shape"]["face_materials"]["+w"] = "red";
    CHECK(whereOf(j) == "t.json:/objects/0/shape/face_materials/+w");
  }
  SECTION("wrong JSON types") {
    json j = goodScene();
    j["objects"][1]["shape"]["vertices"][2][1] = "2.9";
    CHECK(whereOf(j) == "t.json:/objects/1/shape/vertices/2/1");
    j = goodScene();
    j["animation"]["frames"] = "4";
    CHECK(whereOf(j) == "t.json:/animation/frames");
    j = goodScene();
    j["materials"] = json::array();
    CHECK(whereOf(j) == "t.json:/materials");
    j = goodScene();
    j["objects"] = json::object();
    CHECK(whereOf(j) == "t.json:/objects");
    j = goodScene();
    j["objects"][0]["name"] = 7;
    CHECK(whereOf(j) == "t.json:/objects/0/name");
    j = goodScene();
    j["objects"][0]["shape"] = "box";
    CHECK(whereOf(j) == "t.json:/objects/0/shape");
    j = goodScene();
    j["objects"][2]["motion"]["keyframes"] = json::array({5});
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/0");
    j = goodScene();
    j["objects"][0]["shape"]["face_materials"]["-x"] = json::array({"red"});
    CHECK(whereOf(j) == "t.json:/objects/0/shape/face_materials/-x");
    j = goodScene();
    j["camera"]["fov_degrees"] = nullptr;
    CHECK(whereOf(j) == "t.json:/camera/fov_degrees");
  }
  SECTION("missing required keys") {
    json j = goodScene();
    j.erase("objects");
    CHECK(whereOf(j) == "t.json:/objects");
    j = goodScene();
    j.erase("materials");
    CHECK(whereOf(j) == "t.json:/materials");
    j = goodScene();
    j["objects"][1].erase("shape");
    CHECK(whereOf(j) == "t.json:/objects/1/shape");
    j = goodScene();
    j["objects"][1]["shape"].erase("vertices");
    CHECK(whereOf(j) == "t.json:/objects/1/shape/vertices");
    j = goodScene();
    j["objects"][1]["shape"].erase("type");
    CHECK(whereOf(j) == "t.json:/objects/1/shape/type");
    j = goodScene();
    j["objects"][1].erase("name");
    CHECK(whereOf(j) == "t.json:/objects/1/name");
    j = goodScene();
    j["objects"][1].erase("material");
    CHECK(whereOf(j) == "t.json:/objects/1/material");
    j = goodScene();
    j["materials"]["wall"].erase("reflectance");
    CHECK(whereOf(j) == "t.json:/materials/wall/reflectance");
    j = goodScene();
    j["objects"][2]["motion"]["keyframes"][1].erase("time");
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/1/time");
    j = goodScene();
    j["objects"][2]["motion"]["keyframes"][1]["rotate"].erase("degrees");
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/1/rotate/degrees");
    j = goodScene();
    j["objects"][0]["shape"].erase("min");
    CHECK(whereOf(j) == "t.json:/objects/0/shape/min");
    j = goodScene();
    j["animation"].erase("frames");
    CHECK(whereOf(j) == "t.json:/animation/frames");
    j = goodScene();
    j["camera"].erase("look_at");
    CHECK(whereOf(j) == "t.json:/camera/look_at");
  }
  SECTION("objects") {
    json j = goodScene();
    j["objects"][1]["name"] = "room";
    CHECK(whereOf(j) == "t.json:/objects/1/name");
    j["objects"][1]["name"] = "";
    CHECK(whereOf(j) == "t.json:/objects/1/name");
    j["objects"] = json::array();
    CHECK(whereOf(j) == "t.json:/objects");
  }
  SECTION("camera") {
    json j = goodScene();
    j["camera"]["look_at"] = j["camera"]["position"];
    CHECK(whereOf(j) == "t.json:/camera/look_at");
    j = goodScene();
    j["camera"]["up"] = {0, 0, 1};  // along the view direction
    CHECK(whereOf(j) == "t.json:/camera/up");
    j["camera"]["up"] = {0, 1, 0};
    j["camera"]["fov_degrees"] = 180;
    CHECK(whereOf(j) == "t.json:/camera/fov_degrees");
  }
  SECTION("coordinates too large to be meant") {
    CHECK(whereOf(quadScene({{0, 0, 0}, {1e10, 0, 0}, {1e10, 1, 0}, {0, 1, 0}})) ==
          "t.json:/objects/1/shape/vertices");
    json j = goodScene();
    j["objects"][2]["motion"]["keyframes"][0]["translate"] = {0, 1e300, 0};
    CHECK(whereOf(j) == "t.json:/objects/2/motion/keyframes/0/translate");
  }
}

#include "solver/scene/scene_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string_view>

#include "solver/scene/face_loop.h"
#include "solver/scene/obj_file.h"
#include "solver/scene/placement.h"
#include "solver/scene/tracing_precision.h"
#include "solver/util/content_hash.h"
#include "solver/util/error.h"
#include "solver/util/format.h"
#include "solver/util/input_file.h"
#include "solver/util/json_cursor.h"

namespace strad {

namespace {

using nlohmann::json;

constexpr std::string_view kSceneFormat = "strad-scene/1";
// Translations and camera points beyond this (metres) are mistakes; the same bound face_loop.h
// puts on vertices. It keeps every ray's origin within what Embree accepts.
constexpr double kMaxCoordinate = 1e9;
// Consecutive keyframe rotations q0, q1 (as written) with dot(q0, q1) at or below this turn by
// 180 degrees or more; slerp would take the shorter way round, not the one the degrees say.
constexpr double kMinKeyframeQuaternionDot = 1e-6;

// The six faces of a box, named as in "face_materials", each listed counter-clockwise seen
// from outside the box (so that its normal points out): corner index bit 0 is x, 1 is y, 2 is z.
struct BoxSide {
  std::string_view name;
  std::array<int, 4> corners;
};
constexpr std::array<BoxSide, 6> kBoxSides = {{
    {"-x", {0b000, 0b100, 0b110, 0b010}},
    {"+x", {0b001, 0b011, 0b111, 0b101}},
    {"-y", {0b000, 0b001, 0b101, 0b100}},
    {"+y", {0b010, 0b110, 0b111, 0b011}},
    {"-z", {0b000, 0b010, 0b011, 0b001}},
    {"+z", {0b100, 0b101, 0b111, 0b110}},
}};

// The [x, y, z] at c, each component at most kMaxCoordinate in magnitude (`what` names it).
Vec3 boundedVec3(const JsonCursor& c, const std::string& what) {
  const Vec3 v = c.vec3();
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(v[i]) <= kMaxCoordinate))
      c.fail(what + " components must be at most 1e9 in magnitude, found " + formatNumber(v[i]));
  return v;
}

class SceneReader {
 public:
  // `hash` holds the scene text's hash; the reader adds the OBJ files' bytes to it. OBJ files
  // are read within `maxMemoryBytes` (0: no cap).
  SceneReader(const std::string& origin, std::filesystem::path directory, ContentHash& hash,
              uint64_t maxMemoryBytes)
      : origin_(origin),
        directory_(std::move(directory)),
        hash_(hash),
        maxMemoryBytes_(maxMemoryBytes) {}

  Scene read(const JsonCursor& root);

 private:
  void readAnimation(const JsonCursor& c);
  // Refuses a scene too large for its thinnest face (tracing_precision.h).
  void checkTracingPrecision(const JsonCursor& root) const;
  void readMaterials(const JsonCursor& c);
  Material readMaterial(const std::string& name, const JsonCursor& c) const;
  void readCamera(const JsonCursor& c);
  void readObject(const JsonCursor& c);
  void readShape(const JsonCursor& shape, const JsonCursor& object);
  void readBox(const JsonCursor& shape, const JsonCursor& object);
  Motion readMotion(const JsonCursor& c) const;
  Pose readKeyframePose(const JsonCursor& keyframe) const;

  uint32_t materialNamed(const JsonCursor& nameCursor) const;
  // The object's own "material", needed by every face without a material of its own.
  uint32_t objectMaterial(const JsonCursor& object) const {
    return materialNamed(object["material"]);
  }
  // Validates a face loop read at `at` and appends the faces it becomes to the scene.
  void addFace(std::span<const Vec3> loop, uint32_t material, const JsonCursor& at,
               const std::string& context = "");

  const std::string& origin_;
  std::filesystem::path directory_;
  ContentHash& hash_;
  uint64_t maxMemoryBytes_;
  Scene scene_;
  std::map<std::string, uint32_t, std::less<>> materialIndex_;
  std::map<std::string, std::string, std::less<>> objectPointerByName_;
};

Scene SceneReader::read(const JsonCursor& root) {
  if (!root.value().is_object()) root.fail("a scene must be a JSON object");
  const std::string& format = root["format"].string();
  if (format != kSceneFormat)
    root["format"].fail("unsupported format " + inQuotes(format) + ", expected " +
                        inQuotes(kSceneFormat));
  root.allowOnlyKeys(
      {"format", "name", "description", "animation", "materials", "objects", "camera"});

  if (auto name = root.find("name"))
    scene_.name = name->string();
  else
    scene_.name = std::filesystem::path(origin_).stem().string();
  if (auto animation = root.find("animation")) readAnimation(*animation);
  readMaterials(root["materials"]);
  if (auto camera = root.find("camera")) readCamera(*camera);

  std::vector<JsonCursor> objects = root["objects"].elements();
  if (objects.empty()) root["objects"].fail("a scene needs at least one object");
  for (const JsonCursor& object : objects) readObject(object);
  checkTracingPrecision(root);
  return std::move(scene_);
}

void SceneReader::checkTracingPrecision(const JsonCursor& root) const {
  const TracingScale scale = tracingScaleOf(Placement(scene_));
  if (scale.radius <= kMaxRadiusToWidth * scale.width) return;
  const uint32_t object = scene_.faces[scale.thinnestFace].object;
  root["objects"].elements()[object].fail(
      "the scene reaches " + formatNumber(scale.radius) + " m from its centre but a face here is " +
      formatNumber(scale.width) +
      " m wide: single-precision visibility needs the scene's radius "
      "within " +
      formatNumber(kMaxRadiusToWidth) + " widths of its thinnest face, here " +
      formatNumber(scale.radius / scale.width));
}

void SceneReader::readAnimation(const JsonCursor& c) {
  c.allowOnlyKeys({"duration", "frames"});
  Animation& animation = scene_.animation;
  animation.frames = c["frames"].integer();
  if (animation.frames < 1 || animation.frames > kMaxFrames)
    c["frames"].fail("frames must lie in [1, " + std::to_string(kMaxFrames) + "], found " +
                     std::to_string(animation.frames));
  animation.duration = c["duration"].number();
  if (animation.duration < 0.0) c["duration"].fail("duration must not be negative");
  if (animation.frames > 1 && animation.duration == 0.0)
    c["duration"].fail("an animation of more than one frame needs a duration above 0");
}

void SceneReader::readMaterials(const JsonCursor& c) {
  std::optional<JsonCursor> brightest;  // the "emission" of the material that emits most
  double largestEmission = 0, largestReflectance = 0;
  std::string mostReflective;
  for (const auto& [name, material] : c.members()) {
    materialIndex_.emplace(name, uint32_t(scene_.materials.size()));
    const Material& m = scene_.materials.emplace_back(readMaterial(name, material));
    if (maxComponent(m.emission) > largestEmission)
      largestEmission = maxComponent(m.emission), brightest = material["emission"];
    if (maxComponent(m.reflectance) >= largestReflectance)
      largestReflectance = maxComponent(m.reflectance), mostReflective = name;
  }
  const double largestRadiosity = largestEmission / (1 - largestReflectance);
  if (largestRadiosity > kMaxRadiosity)
    brightest->fail("emission " + formatNumber(largestEmission) + " with reflectance " +
                    formatNumber(largestReflectance) + " (material " + inQuotes(mostReflective) +
                    ") allows radiosity up to E / (1 - rho) = " + formatNumber(largestRadiosity) +
                    " W/m^2, above the " + formatNumber(kMaxRadiosity) +
                    " the single-precision solver holds");
}

Material SceneReader::readMaterial(const std::string& name, const JsonCursor& c) const {
  c.allowOnlyKeys({"reflectance", "emission"});
  Material material;
  material.name = name;
  material.reflectance = c["reflectance"].rgb();
  for (int i = 0; i < 3; ++i)
    if (!(material.reflectance[i] >= 0.0 && material.reflectance[i] < 1.0))
      c["reflectance"].fail("reflectance components must lie in [0, 1), found " +
                            std::to_string(material.reflectance[i]));
  if (auto emission = c.find("emission")) {
    material.emission = emission->rgb();
    for (int i = 0; i < 3; ++i)
      if (material.emission[i] < 0.0)
        emission->fail("emission components must not be negative, found " +
                       std::to_string(material.emission[i]));
  }
  return material;
}

void SceneReader::readCamera(const JsonCursor& c) {
  c.allowOnlyKeys({"position", "look_at", "up", "fov_degrees"});
  Camera camera;
  camera.position = boundedVec3(c["position"], "position");
  camera.lookAt = boundedVec3(c["look_at"], "look_at");
  if (auto up = c.find("up")) camera.up = up->vec3();
  if (auto fov = c.find("fov_degrees")) {
    camera.fovDegrees = fov->number();
    if (!(camera.fovDegrees > 0.0 && camera.fovDegrees < 180.0))
      fov->fail("fov_degrees must lie in (0, 180)");
  }
  if (camera.lookAt == camera.position) c["look_at"].fail("look_at must differ from position");
  if (camera.up == Vec3(0.0)) c["up"].fail("up must not be zero");
  const double sine =
      glm::length(glm::cross(unitVector(camera.lookAt - camera.position), unitVector(camera.up)));
  if (!(sine > 1e-9)) c["up"].fail("up must not be parallel to the view direction");
  scene_.camera = camera;
}

uint32_t SceneReader::materialNamed(const JsonCursor& nameCursor) const {
  const std::string& name = nameCursor.string();
  auto it = materialIndex_.find(name);
  if (it == materialIndex_.end()) nameCursor.fail("material " + inQuotes(name) + " is not defined");
  return it->second;
}

void SceneReader::readObject(const JsonCursor& c) {
  c.allowOnlyKeys({"name", "material", "shape", "motion"});
  Object object;
  object.name = c["name"].string();
  if (object.name.empty()) c["name"].fail("an object's name must not be empty");
  auto [previous, inserted] = objectPointerByName_.emplace(object.name, c.pointer());
  if (!inserted)
    c["name"].fail("object name " + inQuotes(object.name) + " is already used by " +
                   previous->second);
  // An undefined material is an error even when face_materials covers every face.
  if (auto material = c.find("material")) materialNamed(*material);

  object.firstFace = uint32_t(scene_.faces.size());
  readShape(c["shape"], c);
  object.faceCount = uint32_t(scene_.faces.size()) - object.firstFace;
  if (auto motion = c.find("motion")) object.motion = readMotion(*motion);
  scene_.objects.push_back(std::move(object));
}

void SceneReader::readShape(const JsonCursor& shape, const JsonCursor& object) {
  const std::string& type = shape["type"].string();
  if (type == "quad" || type == "triangle") {
    shape.allowOnlyKeys({"type", "vertices"});
    const JsonCursor vertices = shape["vertices"];
    std::vector<Vec3> loop;
    for (const JsonCursor& v : vertices.elements(type == "quad" ? 4 : 3, "vertices for a " + type))
      loop.push_back(v.vec3());
    addFace(loop, objectMaterial(object), vertices);
  } else if (type == "box") {
    readBox(shape, object);
  } else if (type == "obj") {
    shape.allowOnlyKeys({"type", "path"});
    const JsonCursor path = shape["path"];
    const uint32_t material = objectMaterial(object);
    const std::filesystem::path file = directory_ / path.string();
    // The faces read so far stay: an OBJ file's estimate comes on top of them.
    const ObjFile obj =
        readObjFile(file, path, maxMemoryBytes_, scene_.faces.size() * sizeof(Face));
    hash_.addPart(obj.bytes);
    scene_.sourceFiles.push_back(file);
    for (std::size_t i = 0; i < obj.loops.size(); ++i)
      addFace(obj.loops[i], material, path,
              inQuotes(file.string()) + " face " + std::to_string(i + 1) + ": ");
  } else {
    shape["type"].fail("unknown shape type " + inQuotes(type) +
                       " (expected quad, triangle, box or obj)");
  }
}

void SceneReader::readBox(const JsonCursor& shape, const JsonCursor& object) {
  shape.allowOnlyKeys({"type", "min", "max", "facing", "face_materials"});
  const Vec3 lo = shape["min"].vec3();
  const Vec3 hi = shape["max"].vec3();
  for (int axis = 0; axis < 3; ++axis)
    if (!(lo[axis] < hi[axis]))
      shape["max"].fail(std::string("max must exceed min in every axis, not so in ") + "xyz"[axis]);
  bool inward = false;
  if (auto facing = shape.find("facing")) {
    const std::string& f = facing->string();
    if (f != "outward" && f != "inward")
      facing->fail("facing must be \"outward\" or \"inward\", found " + inQuotes(f));
    inward = f == "inward";
  }
  std::array<std::optional<uint32_t>, 6> sideMaterial;
  if (auto faceMaterials = shape.find("face_materials")) {
    for (const auto& [key, name] : faceMaterials->members()) {
      // Named, since clang 14 cannot capture a structured binding.
      const std::string_view sideName = key;
      auto side = std::find_if(kBoxSides.begin(), kBoxSides.end(),
                               [sideName](const BoxSide& s) { return s.name == sideName; });
      if (side == kBoxSides.end())
        name.fail("unknown box face " + inQuotes(key) + " (expected -x, +x, -y, +y, -z or +z)");
      sideMaterial[side - kBoxSides.begin()] = materialNamed(name);
    }
  }
  for (std::size_t s = 0; s < kBoxSides.size(); ++s) {
    std::array<Vec3, 4> loop;
    for (int k = 0; k < 4; ++k) {
      const int corner = kBoxSides[s].corners[k];
      loop[k] = Vec3(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
    }
    if (inward) std::reverse(loop.begin(), loop.end());
    addFace(loop, sideMaterial[s] ? *sideMaterial[s] : objectMaterial(object), shape,
            std::string(kBoxSides[s].name) + " face: ");
  }
}

Motion SceneReader::readMotion(const JsonCursor& c) const {
  c.allowOnlyKeys({"keyframes"});
  std::vector<Keyframe> keyframes;
  for (const JsonCursor& k : c["keyframes"].elements()) {
    k.allowOnlyKeys({"time", "translate", "rotate"});
    Keyframe keyframe{k["time"].number(), readKeyframePose(k)};
    if (!keyframes.empty()) {
      const Keyframe& previous = keyframes.back();
      if (!(keyframe.time > previous.time))
        k["time"].fail("keyframe times must increase strictly, found " +
                       std::to_string(keyframe.time) + " after " + std::to_string(previous.time));
      if (glm::dot(previous.pose.rotation, keyframe.pose.rotation) <= kMinKeyframeQuaternionDot)
        k.find("rotate").value_or(k).fail(
            "rotates by 180 degrees or more since the previous keyframe, which slerp would "
            "interpolate the shorter way round: add a keyframe in between");
    }
    keyframes.push_back(keyframe);
  }
  return Motion(std::move(keyframes));
}

Pose SceneReader::readKeyframePose(const JsonCursor& keyframe) const {
  Pose pose;
  if (auto translate = keyframe.find("translate")) {
    pose.translation = boundedVec3(*translate, "translation");
  }
  if (auto rotate = keyframe.find("rotate")) {
    rotate->allowOnlyKeys({"axis", "degrees"});
    const Vec3 axis = (*rotate)["axis"].vec3();
    const double degrees = (*rotate)["degrees"].number();
    if (axis == Vec3(0.0)) (*rotate)["axis"].fail("rotation axis must not have zero length");
    // fmod keeps the angle exact for whole turns and sin/cos accurate for huge ones.
    pose.rotation = glm::angleAxis(glm::radians(std::fmod(degrees, 720.0)), unitVector(axis));
  }
  return pose;
}

void SceneReader::addFace(std::span<const Vec3> loop, uint32_t material, const JsonCursor& at,
                          const std::string& context) {
  std::vector<Polygon> pieces;
  try {
    pieces = splitIntoPlanarFaces(loop);
  } catch (const FaceDefect& defect) {
    at.fail(context + defect.what());
  }
  for (const Polygon& piece : pieces) {
    Face face;
    face.vertexCount = piece.count;
    std::copy(piece.vertices.begin(), piece.vertices.end(), face.local.begin());
    face.object = uint32_t(scene_.objects.size());
    face.material = material;
    scene_.faces.push_back(face);
  }
}

}  // namespace

Scene parseScene(const std::string& text, const std::filesystem::path& origin,
                 uint64_t maxMemoryBytes) {
  const std::string file = origin.string();
  try {
    const json document = parseJson(text, file, maxMemoryBytes);
    // Of the text alone when the scene reads no OBJ file, as before OBJ files counted: the
    // references of such scenes, named by their hash, stay theirs.
    ContentHash hash;
    hash.add(text);
    Scene scene = SceneReader(file, origin.parent_path(), hash, maxMemoryBytes)
                      .read(JsonCursor(document, file));
    scene.contentHash = hash.hex();
    return scene;
  } catch (const json::exception& e) {
    // Anything the cursor's checks did not anticipate.
    throw InputError(file, e.what());
  }
}

Scene loadScene(const std::filesystem::path& path, uint64_t maxMemoryBytes) {
  if (path == "-")
    throw InputError("-", "a scene is read from its file, not from stdin: give the file's path");
  Scene scene = parseScene(readInputFile(path, jsonTextCheck(path.string(), maxMemoryBytes)), path,
                           maxMemoryBytes);
  scene.sourceFiles.insert(scene.sourceFiles.begin(), path);
  return scene;
}

}  // namespace strad

// An animated scene as strad sees it: materials, rigid objects made of planar faces, and the
// frames at which the animation is sampled. Loaded by scene_loader.h; placed in world space at a
// frame by placement.h.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solver/scene/motion.h"
#include "solver/util/geometry.h"

namespace strad {

// Radiosity is single precision (hr/element.h). The largest radiosity a scene's solution can
// reach, the largest emission over (1 - the largest reflectance), must not exceed this: a
// factor 3e8 below a float's 3.4e38 leaves room for the solver's sums (estimated form factor
// row sums above 1 in the iterations, push-pull's area-weighted sums).
inline constexpr double kMaxRadiosity = 1e30;

struct Material {
  std::string name;
  glm::dvec3 reflectance{0.0};  // each component in [0, 1)
  glm::dvec3 emission{0.0};     // exitance, W/m^2, each component >= 0
  bool emits() const { return maxComponent(emission) > 0.0; }
};

// A planar convex face (triangle or quad) in its object's local coordinates.
struct Face {
  std::array<Vec3, 4> local{};
  int vertexCount = 0;
  uint32_t object = 0;
  uint32_t material = 0;
};

struct Object {
  std::string name;
  uint32_t firstFace = 0;
  uint32_t faceCount = 0;
  Motion motion;
};

// Element time ranges are 16-bit (hr/element.h): a scene has at most this many frames.
inline constexpr int kMaxFrames = 65535;

// Frame k shows time t_k = k * duration / frames.
struct Animation {
  double duration = 0.0;
  int frames = 1;
  double frameTime(int k) const { return frames > 0 ? k * duration / frames : 0.0; }
};

struct Camera {
  Vec3 position{0.0}, lookAt{0.0, 0.0, -1.0}, up{0.0, 1.0, 0.0};
  double fovDegrees = 60.0;
};

struct Scene {
  std::string name;
  Animation animation;
  std::vector<Material> materials;
  std::vector<Object> objects;
  std::vector<Face> faces;  // grouped by object: object o owns [firstFace, firstFace + faceCount)
  std::optional<Camera> camera;
  // For reports: the hash of the scene file's bytes, then of each OBJ file's in the order read
  // (scene_loader.h).
  std::string contentHash;
  // The files read: the scene file (when loaded from one) and its OBJ files, which no output
  // of the run may overwrite.
  std::vector<std::filesystem::path> sourceFiles;

  const Material& materialOf(uint32_t face) const { return materials[faces[face].material]; }
};

}  // namespace strad

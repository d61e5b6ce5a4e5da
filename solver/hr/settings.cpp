#include "solver/hr/settings.h"

#include "solver/hr/frame_windows.h"
#include "solver/scene/placement.h"
#include "solver/scene/scene.h"

namespace strad {

namespace {

double totalArea(const Scene& scene) {
  double total = 0;
  for (const Face& face : scene.faces) {
    Polygon local;
    local.count = face.vertexCount;
    for (int i = 0; i < face.vertexCount; ++i) local.vertices[i] = face.local[i];
    total += local.area();
  }
  return total;
}

double defaultEps(Mode mode, const Placement& placement) {
  return mode == Mode::SpaceTime && placement.hasRelativeMotion() ? kSpaceTimeEps
                                                                  : kFrameByFrameEps;
}

}  // namespace

TimeBasis defaultTimeBasis(Mode mode, const Placement& placement) {
  return mode == Mode::SpaceTime && placement.hasRelativeMotion() ? TimeBasis::Linear
                                                                  : TimeBasis::Constant;
}

SolverSettings resolveSettings(const SolverSettings& given, Mode mode, const Placement& placement) {
  const double total = totalArea(placement.scene());
  SolverSettings resolved = given;
  if (given.minArea > 0)
    resolved.minAreaFraction = total > 0 ? given.minArea / total : 0.0;
  else
    resolved.minArea = given.minAreaFraction * total;
  if (!resolved.eps) resolved.eps = defaultEps(mode, placement);
  if (!resolved.timeBasis) resolved.timeBasis = defaultTimeBasis(mode, placement);
  // Windows only where something moves: without relative motion the whole animation costs
  // what a frame costs, and each window would cost it again.
  if (mode == Mode::SpaceTime)
    resolved.windowFrames =
        placement.hasRelativeMotion()
            ? resolvedWindowFrames(given.windowFrames,
                                   given.given && given.given->count("window_frames"),
                                   placement.frames())
            : 0;
  return resolved;
}

std::vector<std::string> defaultSettingKeys(const SolverSettings& settings) {
  if (!settings.given) return {};
  const std::set<std::string>& given = *settings.given;
  // The smallest area is one setting given in either of two forms.
  const bool areaGiven = given.count("min_area") || given.count("min_area_fraction");
  std::vector<std::string> defaults;
  forEachField(
      [&](const char* key, const auto&) {
        const std::string k = key;
        const bool isArea = k == "min_area" || k == "min_area_fraction";
        if (isArea ? !areaGiven : !given.count(k)) defaults.push_back(k);
      },
      settings);
  return defaults;
}

}  // namespace strad

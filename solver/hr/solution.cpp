#include "solver/hr/solution.h"

#include "solver/scene/placement.h"

namespace strad {

namespace {

constexpr auto kAdd = [](const char*, auto& sum, const auto& term) { sum += term; };

}  // namespace

PhaseTimes& PhaseTimes::operator+=(const PhaseTimes& o) {
  forEachField(kAdd, *this, o);
  return *this;
}

Counts& Counts::operator+=(const Counts& o) {
  forEachField(kAdd, *this, o);
  return *this;
}

void Solution::addFrame(const std::vector<Rgb>& radiosity) {
  for (size_t i = 0; i < radiosity.size(); ++i) objects[i].perFrame.push_back(radiosity[i]);
}

Solution emptySolution(Mode mode, const Placement& placement, const SolverSettings& settings) {
  const Scene& scene = placement.scene();
  Solution solution;
  solution.mode = mode;
  solution.frames = scene.animation.frames;
  solution.settings = settings;
  for (const Object& object : scene.objects) {
    ObjectRadiosity o;
    o.name = object.name;
    for (uint32_t f = object.firstFace; f < object.firstFace + object.faceCount; ++f)
      o.area += placement.facePolygon(f, 0).area();
    solution.objects.push_back(std::move(o));
  }
  return solution;
}

}  // namespace strad

#include "solver/report/reference_report.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "solver/report/schema.h"
#include "solver/util/format.h"

namespace strad {

namespace {

// The shortest decimal that reads back as the same float, as a double the JSON writer prints
// as short: a float's 7 to 9 digits rather than the 17 of the double it widens to, and read
// back exactly (a solve at the reference's own settings is 0 from it).
double shortestFloat(float x) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  return std::strtod(std::string(text, end).c_str(), nullptr);
}

nlohmann::json valuesToJson(const std::vector<std::vector<Rgb>>& frames) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::vector<Rgb>& values : frames) {
    nlohmann::json flat = nlohmann::json::array();
    for (const Rgb& b : values)
      for (int c = 0; c < 3; ++c) flat.push_back(shortestFloat(b[c]));
    out.push_back(std::move(flat));
  }
  return out;
}

// A radiosity component as the reference's solve held it: a float >= 0. A larger number would
// be infinite as a float, and its square overflows the error's sums.
float readComponent(const JsonCursor& c) {
  const double x = c.number();
  if (x < 0) c.fail("radiosity must not be negative, found " + c.value().dump());
  if (x > std::numeric_limits<float>::max())
    c.fail("is " + c.value().dump() + ", beyond a float (at most " +
           formatNumber(std::numeric_limits<float>::max()) +
           "): a reference holds its solve's single-precision radiosity");
  return float(x);
}

std::vector<std::vector<Rgb>> readValues(const JsonCursor& c, size_t frames, size_t points) {
  std::vector<std::vector<Rgb>> out;
  const std::vector<JsonCursor> perFrame = c.elements(frames, "frames (one a reference frame)");
  for (const JsonCursor& frame : perFrame) {
    const std::vector<JsonCursor> numbers =
        frame.elements(3 * points, "numbers (r, g, b at each grid point)");
    std::vector<Rgb> values(points);
    for (size_t i = 0; i < points; ++i)
      values[i] = Rgb(readComponent(numbers[3 * i]), readComponent(numbers[3 * i + 1]),
                      readComponent(numbers[3 * i + 2]));
    out.push_back(std::move(values));
  }
  return out;
}

nlohmann::json solvedSelfErrorToJson(const Reference& r) {
  nlohmann::json self = {
      {"method",
       "the same frame-by-frame solve at coarser settings (coarser_settings: eps and min area "
       "times a factor) and coarsest (the factor squared), judged against this one on the same "
       "grid and frames, non-emitting faces; error and smooth_error are the coarser solve's"},
      {"max_rel_rms", r.selfErrorMax()},
      {"coarser_settings", r.coarserSettings},
      {"error", r.selfError},
      {"smooth_error", r.smoothSelfError},
      {"coarsest_settings", r.coarsestSettings},
      {"coarsest_error", r.coarsestError}};
  const double factor = *r.coarserSettings.eps / *r.settings.eps;
  if (const auto estimate = estimateFromConvergence(r.selfError.max, r.coarsestError.max, factor))
    self["convergence"] = {{"order", estimate->order}, {"estimated_max_rel_rms", estimate->error}};
  return self;
}

nlohmann::json tracedSelfErrorToJson(const Reference& r) {
  return {{"method",
           "the standard error of the path-traced estimates, per frame sqrt(sum w |sigma|^2 / "
           "sum w |R|^2) over the non-emitting points: what the reference's noise adds, in "
           "quadrature, to the error of a solution judged against it"},
          {"max_rel_rms", r.selfErrorMax()},
          {"error", r.selfError}};
}

// The keys that say how the reference was made, by its method.
nlohmann::json methodToJson(const Reference& r) {
  if (r.method == ReferenceMethod::PathTracing)
    return {{"method", referenceMethodName(r.method)},
            {"path_tracing",
             {{"paths_per_point", r.pathTracing.pathsPerPoint}, {"seed", r.pathTracing.seed}}}};
  return {{"method", referenceMethodName(r.method)}, {"settings", r.settings}};
}

// The method keys of a reference (none before path tracing: hierarchical).
ReferenceMethod readMethod(const JsonCursor& c) {
  const auto method = c.find("method");
  if (!method || method->string() == referenceMethodName(ReferenceMethod::HierarchicalRadiosity))
    return ReferenceMethod::HierarchicalRadiosity;
  if (method->string() == referenceMethodName(ReferenceMethod::PathTracing))
    return ReferenceMethod::PathTracing;
  method->fail("is neither \"hierarchical-radiosity\" nor \"path-tracing\"");
}

}  // namespace

const char* referenceMethodName(ReferenceMethod method) {
  return method == ReferenceMethod::PathTracing ? "path-tracing" : "hierarchical-radiosity";
}

std::string pathTracingKey(const PathTracingSettings& settings) {
  return "path-tracing paths=" + std::to_string(settings.pathsPerPoint) +
         " seed=" + std::to_string(settings.seed);
}

PathTracingSettings readPathTracing(const JsonCursor& c) {
  PathTracingSettings settings;
  settings.pathsPerPoint = c["paths_per_point"].integer();
  if (settings.pathsPerPoint < 1) c["paths_per_point"].fail("must be >= 1");
  settings.seed = c["seed"].count();
  return settings;
}

std::optional<ConvergenceEstimate> estimateFromConvergence(double d1, double d2, double factor) {
  if (!(d1 > 0) || !(d2 > d1) || !(factor > 1)) return std::nullopt;
  const double q = (d2 / d1) * (d2 / d1);
  // The positive root of r^2 - q r + (1 - q) = 0, which is > 1 for q > 1.
  const double r = (q + std::sqrt(q * q + 4 * (q - 1))) / 2;
  ConvergenceEstimate estimate;
  estimate.order = std::log(r) / (2 * std::log(factor));
  estimate.error = d1 / std::sqrt(r + 1);
  return estimate;
}

nlohmann::json referenceToJson(const Reference& r, const ReportContext& context) {
  const bool traced = r.method == ReferenceMethod::PathTracing;
  nlohmann::json j = {{"format", kReferenceFormat},
                      {"scene", r.scene},
                      {"scene_hash", r.sceneHash},
                      {"scene_path", context.scenePath},
                      {"animation_frames", r.animationFrames}};
  j.update(methodToJson(r));
  j.update({{"frames", r.samples.frames},
            {"grid",
             {{"spacing_m", r.gridSpacing},
              {"points", r.samples.radiosity.empty() ? 0 : r.samples.radiosity.front().size()}}},
            {"converged", r.converged},
            {"self_error", traced ? tracedSelfErrorToJson(r) : solvedSelfErrorToJson(r)}});
  if (traced)
    j["timing"] = {{"total_s", r.solveSeconds}};
  else
    j["timing"] = {{"total_s", r.solveSeconds},
                   {"coarser_s", r.coarserSeconds},
                   {"coarsest_s", r.coarsestSeconds}};
  j["radiosity"] = valuesToJson(r.samples.radiosity);
  // A path-traced reference's smooth values are its point estimates: not written twice.
  if (!traced) j["smooth_radiosity"] = valuesToJson(r.samples.smooth);
  j["run"] = runToJson(context.run);
  return j;
}

Reference readReference(const JsonDocument& document, const Scene& scene) {
  const JsonCursor c = document.root();
  Reference r;
  r.sceneHash = c["scene_hash"].string();
  if (r.sceneHash != scene.contentHash)
    c["scene_hash"].fail("is " + r.sceneHash + " but the scene's is " + scene.contentHash +
                         ": a reference of another scene (or of another version of it)");
  r.scene = c["scene"].string();
  r.animationFrames = c["animation_frames"].integer();
  if (r.animationFrames != scene.animation.frames)
    c["animation_frames"].fail("differs from the scene's " +
                               std::to_string(scene.animation.frames));
  r.method = readMethod(c);
  const bool traced = r.method == ReferenceMethod::PathTracing;
  if (traced)
    r.pathTracing = readPathTracing(c["path_tracing"]);
  else
    r.settings = readSettings(c["settings"]);
  for (const JsonCursor& frame : c["frames"].elements()) {
    const int k = frame.integer();
    if (k < 0 || k >= r.animationFrames) frame.fail("is outside the animation");
    if (!r.samples.frames.empty() && k <= r.samples.frames.back())
      frame.fail("frames must increase");
    r.samples.frames.push_back(k);
  }
  if (r.samples.frames.empty()) c["frames"].fail("no frame");
  const JsonCursor grid = c["grid"];
  r.gridSpacing = grid["spacing_m"].number();
  if (!(r.gridSpacing > 0)) grid["spacing_m"].fail("must be > 0");
  const uint64_t points = EvaluationGrid::pointCount(scene, r.gridSpacing);
  if (grid["points"].count() != points)
    grid["points"].fail("the scene's grid at this spacing has " + std::to_string(points) +
                        " points");
  r.converged = c["converged"].boolean();
  const size_t frames = r.samples.frames.size();
  const JsonCursor self = c["self_error"];
  r.selfError = readDifference(self["error"], frames);
  const JsonCursor timing = c["timing"];
  r.solveSeconds = timing["total_s"].nonNegativeNumber();
  r.samples.radiosity = readValues(c["radiosity"], frames, points);
  if (traced) {
    r.smoothSelfError = r.selfError;
    r.samples.smooth = r.samples.radiosity;
    return r;
  }
  r.coarserSettings = readSettings(self["coarser_settings"]);
  r.smoothSelfError = readDifference(self["smooth_error"], frames);
  r.coarsestSettings = readSettings(self["coarsest_settings"]);
  r.coarsestError = readDifference(self["coarsest_error"], frames);
  r.coarserSeconds = timing["coarser_s"].nonNegativeNumber();
  r.coarsestSeconds = timing["coarsest_s"].nonNegativeNumber();
  r.samples.smooth = readValues(c["smooth_radiosity"], frames, points);
  return r;
}

nlohmann::json referenceSummaryToJson(const Reference& r, const std::string& file) {
  nlohmann::json j = {{"file", file}, {"scene_hash", r.sceneHash}};
  j.update(methodToJson(r));
  j.update({{"frames", r.samples.frames},
            {"grid_spacing_m", r.gridSpacing},
            {"self_error", r.selfErrorMax()},
            {"converged", r.converged}});
  return j;
}

}  // namespace strad

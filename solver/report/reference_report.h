// "strad-reference/1" files (SPEC section 5): a converged frame-by-frame solution at every Nth
// frame, sampled on an evaluation grid, with its own estimated error. Written by `strad
// reference`, read back (validated against the scene) by everything judged against it.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "solver/analysis/grid_frames.h"
#include "solver/analysis/path_traced_grid.h"
#include "solver/report/report.h"

namespace strad {

inline constexpr const char* kReferenceFormat = "strad-reference/1";

// How a reference was computed: a frame-by-frame solve at fine settings, or path tracing
// (analysis/path_traced_grid.h).
enum class ReferenceMethod { HierarchicalRadiosity, PathTracing };
const char* referenceMethodName(ReferenceMethod method);

struct Reference {
  std::string scene, sceneHash;
  int animationFrames = 0;
  ReferenceMethod method = ReferenceMethod::HierarchicalRadiosity;
  double gridSpacing = 0;  // m, EvaluationGrid::withSpacing
  // At every stride-th frame. A path-traced reference's point estimates are its smooth values
  // too: there is no element to be constant over.
  GridFrames samples;
  bool converged = true;  // every frame of the reference's and its self-error's solves converged
  // The self-error. Of a hierarchical reference: the same solve at coarser settings (eps and
  // min area times the factor f) and at coarsest (times f^2), each judged against this one. Of
  // a path-traced one: its standard error, sqrt(sum w |sigma|^2 / sum w |R|^2) per frame over
  // the non-emitting points, which adds in quadrature to the error of what it judges.
  RadiosityDifference selfError, smoothSelfError;
  double solveSeconds = 0;  // wall time
  // A hierarchical reference's settings and its self-error's solves.
  SolverSettings settings, coarserSettings, coarsestSettings;
  RadiosityDifference coarsestError;  // coarsest against this
  double coarserSeconds = 0, coarsestSeconds = 0;
  // A path-traced reference's paths.
  PathTracingSettings pathTracing;

  // The headline self-error, the largest over the frames, as the sweeps' errors are judged.
  // Conservative for a hierarchical reference: it holds the coarser solve's own error.
  double selfErrorMax() const { return selfError.max; }
};

// The paths of a path-traced reference as one line, "path-tracing paths=4096 seed=1": two
// references with the same line (and scene, frames and grid) hold the same values.
std::string pathTracingKey(const PathTracingSettings& settings);
// A reference's or a summary's "path_tracing" object.
PathTracingSettings readPathTracing(const JsonCursor& c);

// The reference's own error estimated from the convergence study, when the errors shrink as a
// power of the fineness and are independent of each other (they add in quadrature): with d1,
// d2 the coarser and coarsest differences, e the reference's error, e f^p and e f^2p theirs,
// d1^2 = e^2 (f^2p + 1) and d2^2 = e^2 (f^4p + 1), so f^2p = r solves r^2 - q r + (1 - q) = 0
// with q = (d2 / d1)^2, and e = d1 / sqrt(r + 1). Nothing when d2 <= d1 (no convergence seen).
struct ConvergenceEstimate {
  double order = 0;  // p
  double error = 0;  // e
};
std::optional<ConvergenceEstimate> estimateFromConvergence(double coarserDifference,
                                                           double coarsestDifference,
                                                           double factor);

// The reference's JSON; radiosities as the shortest decimals of their floats.
nlohmann::json referenceToJson(const Reference& reference, const ReportContext& context);

// Reads a strad-reference/1 document of `scene`. Throws InputError naming the file (and a JSON
// pointer) when it is malformed or truncated (missing keys, frames outside the animation,
// arrays that do not fit the grid) or of another scene (scene_hash).
Reference readReference(const JsonDocument& document, const Scene& scene);

// What a report judged against a reference says about it: file, scene_hash, method, settings
// (a hierarchical reference's) or path_tracing, frames, grid spacing, the self-error and
// whether the reference converged.
nlohmann::json referenceSummaryToJson(const Reference& reference, const std::string& file);

}  // namespace strad

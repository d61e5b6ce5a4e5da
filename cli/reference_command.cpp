// strad reference SCENE [--method hierarchical-radiosity|path-tracing] [--stride N]
// [--grid-spacing X] [--coarser-factor X | --paths N --seed N] [--cross-check FILE] [settings]
// [--report FILE]: a converged answer at every Nth frame on an evaluation grid, with its
// self-error (SPEC section 5), from a fine frame-by-frame solve or from path tracing.

#include <cmath>
#include <iostream>
#include <set>

#include "baseline/frame_by_frame.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "cli/solver_options.h"
#include "solver/analysis/reference_error.h"
#include "solver/report/reference_report.h"
#include "solver/report/schema.h"
#include "solver/scene/placement.h"
#include "solver/util/error.h"
#include "solver/util/format.h"
#include "solver/util/timer.h"

namespace strad {

namespace {

// 10x and 8x finer than the defaults (eps 0.001, min area 0.004 m^2). The error against a
// reference shrinks about as eps^0.7 and barely with min area (docs/accuracy.md), so eps buys
// the accuracy; one ACTOR or LIGHT frame at these takes about a minute on 2 cores.
constexpr double kReferenceEps = 0.0001;
constexpr double kReferenceMinArea = 0.0005;
// Every 5th frame: 15 frames of a 75-frame animation, a reference of minutes.
constexpr int kDefaultStride = 5;
// Points 0.25 m apart: about 4,000 on ACTOR or LIGHT, 12 to 24 across each wall, 4 on the
// smallest box faces; enough for an area-weighted RMS over the scene, and a reference of a few
// MB (twice as dense is 4 times the size for the same figures within a few percent of them).
constexpr double kDefaultGridSpacing = 0.25;
constexpr double kDefaultCoarserFactor = 2;

struct ReferencePlan {
  ReferenceMethod method = ReferenceMethod::HierarchicalRadiosity;
  SolverSettings settings;
  int stride = kDefaultStride;
  double gridSpacing = kDefaultGridSpacing;
  double coarserFactor = kDefaultCoarserFactor;
  PathTracingSettings pathTracing;
  std::string crossCheck;  // a reference file to compare with this one, if any
  std::set<std::string> tracingFlags, solvingFlags;  // each method's own flags, as given
};

std::vector<int> referenceFrames(const Scene& scene, int stride) {
  std::vector<int> frames;
  for (int k = 0; k < scene.animation.frames; k += stride) frames.push_back(k);
  return frames;
}

// What a reference of either method says of its scene and its grid.
Reference referenceOf(const Scene& scene, const ReferencePlan& plan) {
  Reference r;
  r.scene = scene.name;
  r.sceneHash = scene.contentHash;
  r.animationFrames = scene.animation.frames;
  r.method = plan.method;
  r.gridSpacing = plan.gridSpacing;
  return r;
}

// The frame-by-frame solve of `frames` at `settings`, sampled on `grid`; adds to *seconds and
// clears *converged when a frame did not converge.
GridFrames solveReferenceFrames(const Scene& scene, const SolverSettings& settings,
                                const EvaluationGrid& grid, const std::vector<int>& frames,
                                ProgressBar& bar, int& done, int total, double& seconds,
                                bool& converged) {
  const auto start = Clock::now();
  const SolveSetup setup(scene, settings);
  GridFrameSampler sampler(grid, frames);
  for (int k : frames) {
    // The bar counts the frames of all the reference's solves.
    const auto solver = solveOneFrame(setup, k, [&](const ProgressReport& inFrame) {
      ProgressReport report = inFrame;
      report.frameBegin = done;
      report.frameEnd = done + 1;
      report.frames = total;
      bar.update(report);
    });
    ++done;
    converged = converged && solver->converged();
    sampler.observe(solver->hierarchy(), FrameWindow{k, k + 1});
  }
  seconds += secondsSince(start);
  return sampler.finish();
}

// `settings` resolved (both forms of the smallest area set), eps and the smallest area times
// `factor`.
SolverSettings coarsened(SolverSettings settings, double factor) {
  settings.eps = *settings.eps * factor;
  settings.minArea *= factor;
  settings.minAreaFraction *= factor;
  return settings;
}

// The flag that set the smallest area, or `otherwise` when it is the reference's default.
std::string areaFlag(const SolverSettings& settings, const std::string& otherwise) {
  if (settings.given->count("min_area")) return "--min-area";
  if (settings.given->count("min_area_fraction")) return "--min-area-fraction";
  return otherwise;
}

// The self-error's coarsest solve multiplies eps and the smallest area by the factor squared:
// refused before any solving when that leaves it no settings a solve can have (a number beyond
// a double, an element larger than the whole scene, as --min-area-fraction refuses).
void checkCoarsestSettings(const SolverSettings& resolved, double factor) {
  const double square = factor * factor;
  const std::string why =
      "the self-error's coarsest solve multiplies eps and the smallest area "
      "by --coarser-factor squared";
  if (!std::isfinite(square))
    throw InputError("--coarser-factor",
                     formatNumber(factor) + " squared overflows a double: " + why);
  if (!std::isfinite(*resolved.eps * square))
    throw InputError("--eps", formatNumber(*resolved.eps) + " times " + formatNumber(square) +
                                  " overflows a double: " + why);
  if (!(resolved.minAreaFraction * square < 1))
    throw InputError(areaFlag(resolved, "--coarser-factor"),
                     "the smallest area, " + formatNumber(resolved.minArea) + " m^2, times " +
                         formatNumber(square) + " is not below the scene's total area: " + why +
                         ", which must stay below it");
}

Reference computeReference(const Scene& scene, const ReferencePlan& plan) {
  Reference r = referenceOf(scene, plan);
  r.settings = resolveSettings(plan.settings, Mode::FrameByFrame, Placement(scene));
  checkCoarsestSettings(r.settings, plan.coarserFactor);
  r.coarserSettings = coarsened(r.settings, plan.coarserFactor);
  r.coarsestSettings = coarsened(r.coarserSettings, plan.coarserFactor);
  const std::vector<int> frames = referenceFrames(scene, plan.stride);
  // Held at once, in radiosities (12 bytes) per point and frame: the leaf and smooth radiosity
  // of the three solves (6), and the reference's two again as JSON numbers (3 of 16 bytes: 4
  // each) and as text (3 of about 10 bytes: 3 each).
  constexpr double kValuesPerFrame = 6 + 2 * 4 + 2 * 3;
  EvaluationGrid::checkMemoryCap(scene, plan.gridSpacing, kValuesPerFrame * double(frames.size()),
                                 plan.settings.maxMemoryBytes);
  const EvaluationGrid grid = EvaluationGrid::withSpacing(scene, plan.gridSpacing);
  GridFrames coarser, coarsest;
  {
    ProgressBar bar;
    int done = 0;
    const int total = 3 * int(frames.size());
    r.samples = solveReferenceFrames(scene, r.settings, grid, frames, bar, done, total,
                                     r.solveSeconds, r.converged);
    coarser = solveReferenceFrames(scene, r.coarserSettings, grid, frames, bar, done, total,
                                   r.coarserSeconds, r.converged);
    coarsest = solveReferenceFrames(scene, r.coarsestSettings, grid, frames, bar, done, total,
                                    r.coarsestSeconds, r.converged);
  }
  const ReferenceError self = errorAgainstReference(grid, r.samples, coarser);
  r.selfError = self.error;
  r.smoothSelfError = self.smoothError;
  r.coarsestError = errorAgainstReference(grid, r.samples, coarsest).error;
  // Solves cut short alike can agree however far they are from converged (all stopped before
  // refining, they are 0 apart): the self-error then bounds nothing.
  if (!r.converged)
    std::cerr << "warning: a frame of the reference or of its self-error's solves stopped before "
                 "converging (at --max-iterations, or where single precision stalls short of "
                 "--tolerance): the reference says \"converged\": false, and its self-error ("
              << formatNumber(100 * r.selfErrorMax()) << " %) does not bound its own error\n";
  return r;
}

// Path tracing at every reference frame (analysis/path_traced_grid.h), its standard error
// as the self-error.
Reference computePathTracedReference(const Scene& scene, const ReferencePlan& plan) {
  Reference r = referenceOf(scene, plan);
  r.pathTracing = plan.pathTracing;
  r.samples.frames = referenceFrames(scene, plan.stride);
  // Held at once, per point and frame: the estimate and its standard error, and the estimate
  // again as JSON numbers and as text (as computeReference counts them).
  constexpr double kValuesPerFrame = 2 + 4 + 3;
  EvaluationGrid::checkMemoryCap(scene, plan.gridSpacing,
                                 kValuesPerFrame * double(r.samples.frames.size()),
                                 plan.settings.maxMemoryBytes);
  const EvaluationGrid grid = EvaluationGrid::withSpacing(scene, plan.gridSpacing);
  const auto start = Clock::now();
  const Placement placement(scene);
  const Visibility visibility(placement);
  const GridPathTracer tracer(visibility, grid);
  // The estimates plus their standard errors, judged against the estimates over the
  // non-emitting points: the noise relative to them.
  std::vector<std::vector<Rgb>> plusNoise;
  {
    ProgressBar bar;
    const int total = int(r.samples.frames.size());
    for (int k : r.samples.frames) {
      const int done = int(plusNoise.size());
      bar.update(ProgressReport{.frameBegin = done, .frameEnd = done + 1, .frames = total});
      PathTracedFrame traced = tracer.trace(k, plan.pathTracing);
      for (size_t i = 0; i < traced.standardError.size(); ++i)
        traced.standardError[i] += traced.radiosity[i];
      r.samples.radiosity.push_back(std::move(traced.radiosity));
      plusNoise.push_back(std::move(traced.standardError));
    }
  }
  r.solveSeconds = secondsSince(start);
  r.samples.smooth = r.samples.radiosity;
  r.selfError = grid.relativeRms(r.samples.radiosity, plusNoise, false);
  r.smoothSelfError = r.selfError;
  return r;
}

// How far another reference of the scene, at the same frames on the same grid, is from this
// one: its values judged against this one's as a solution is.
nlohmann::json crossCheckToJson(const Scene& scene, const Reference& reference,
                                const std::string& path, uint64_t maxMemoryBytes) {
  const Reference other =
      readReference(JsonDocument(path, kReferenceFormat, maxMemoryBytes), scene);
  if (other.samples.frames != reference.samples.frames ||
      other.gridSpacing != reference.gridSpacing)
    throw InputError("--cross-check", path +
                                          " is not at this reference's frames on its grid "
                                          "(--stride and --grid-spacing)");
  const EvaluationGrid grid = EvaluationGrid::withSpacing(scene, reference.gridSpacing);
  const ReferenceError difference = errorAgainstReference(grid, reference.samples, other.samples);
  nlohmann::json j = referenceSummaryToJson(other, path);
  j["difference"] = difference.error;
  j["smooth_difference"] = difference.smoothError;
  return j;
}

// Each method's options, refused with the other's: a setting that changes nothing is a mistake.
void checkMethodOptions(const ReferencePlan& plan) {
  if (plan.method == ReferenceMethod::HierarchicalRadiosity) {
    if (!plan.tracingFlags.empty())
      throw InputError(*plan.tracingFlags.begin(), "is an option of --method path-tracing");
    return;
  }
  if (!plan.solvingFlags.empty())
    throw InputError(*plan.solvingFlags.begin(), "is an option of --method hierarchical-radiosity");
  for (const std::string& key : *plan.settings.given)
    if (key != "threads")
      throw InputError("--method", "path-tracing solves no hierarchy, but a solver setting (" +
                                       key +
                                       ") was given: it takes --paths, --seed, --threads "
                                       "and the grid's options");
}

}  // namespace

int runReferenceCommand(const Arguments& arguments) {
  std::string scenePath, destination = "-";
  ReferencePlan plan;
  plan.settings.eps = kReferenceEps;
  plan.settings.minArea = kReferenceMinArea;
  CommandLine commandLine(
      "reference SCENE [--method METHOD] [--stride N] [--report FILE] [options]",
      "Computes a converged answer at every Nth frame of SCENE and writes a strad-reference/1\n"
      "file: the radiosity at those frames on an evaluation grid, and its self-error.\n"
      "--method hierarchical-radiosity (the default) solves the frames frame by frame at fine\n"
      "settings, keeps the leaf radiosity and its smooth reconstruction, and takes as its\n"
      "self-error the same frames solved at settings coarser by --coarser-factor (eps and min\n"
      "area times it) and by its square, judged against the reference, with the reference's\n"
      "own error estimated from them. --method path-tracing estimates the radiosity at each\n"
      "point by --paths Monte Carlo paths, with no hierarchy; its self-error is its standard\n"
      "error. `strad solve --reference` and `strad sweep` judge solutions against either.");
  commandLine.addPositional("SCENE", "the scene file (strad-scene/1 JSON)", &scenePath);
  addReportOption(commandLine, &destination);
  commandLine.addOption(
      "--method", "METHOD",
      "hierarchical-radiosity or path-tracing (default hierarchical-radiosity)",
      [&plan](const std::string& v) {
        plan.method =
            parseChoice("--method", v, {"hierarchical-radiosity", "path-tracing"}) == "path-tracing"
                ? ReferenceMethod::PathTracing
                : ReferenceMethod::HierarchicalRadiosity;
      });
  commandLine.addOption(
      "--stride", "N",
      "solve frames 0, N, 2N, ... (>= 1; default " + std::to_string(plan.stride) + ")",
      [&plan](const std::string& v) { plan.stride = parseInteger("--stride", v, 1); });
  commandLine.addOption("--grid-spacing", "X",
                        "evaluation grid points about X m apart on every face, at least 2 per "
                        "side (> 0; default " +
                            formatNumber(plan.gridSpacing) + ")",
                        [&plan](const std::string& v) {
                          plan.gridSpacing = parsePositiveNumber("--grid-spacing", v);
                        });
  commandLine.addOption("--coarser-factor", "X",
                        "hierarchical radiosity: the self-error's solves multiply eps and min "
                        "area by X and X^2 (> 1; default " +
                            formatNumber(plan.coarserFactor) + ")",
                        [&plan](const std::string& v) {
                          plan.coarserFactor = parsePositiveNumber("--coarser-factor", v);
                          if (!(plan.coarserFactor > 1))
                            throw InputError("--coarser-factor", "must be > 1, got " + v);
                          plan.solvingFlags.insert("--coarser-factor");
                        });
  commandLine.addOption("--paths", "N",
                        "path tracing: paths per grid point (>= 1; default " +
                            std::to_string(plan.pathTracing.pathsPerPoint) + ")",
                        [&plan](const std::string& v) {
                          plan.pathTracing.pathsPerPoint = parseInteger("--paths", v, 1);
                          plan.tracingFlags.insert("--paths");
                        });
  commandLine.addOption("--seed", "N",
                        "path tracing: the random streams' seed (>= 0; default " +
                            std::to_string(plan.pathTracing.seed) + ")",
                        [&plan](const std::string& v) {
                          plan.pathTracing.seed = uint64_t(parseInteger("--seed", v, 0));
                          plan.tracingFlags.insert("--seed");
                        });
  commandLine.addOption("--cross-check", "FILE",
                        "another reference of SCENE at the same frames and grid: the report "
                        "gives its difference from this one (cross_check)",
                        [&plan](const std::string& v) { plan.crossCheck = v; });
  addSolverOptions(commandLine, &plan.settings);
  if (!commandLine.parse(arguments)) return 0;
  checkMethodOptions(plan);
  // --min-area-fraction replaces the default smallest area as --min-area does.
  if (plan.settings.given->count("min_area_fraction")) plan.settings.minArea = 0;
  // One line: some 400,000 numbers, which indentation would put one a line.
  solveAndReport(
      scenePath, plan.settings, destination, 0,
      [&plan](const Scene& scene, const ReportContext& context) {
        const Reference reference = plan.method == ReferenceMethod::PathTracing
                                        ? computePathTracedReference(scene, plan)
                                        : computeReference(scene, plan);
        nlohmann::json report = referenceToJson(reference, context);
        if (!plan.crossCheck.empty())
          report["cross_check"] =
              crossCheckToJson(scene, reference, plan.crossCheck, plan.settings.maxMemoryBytes);
        return report;
      },
      -1);
  return 0;
}

}  // namespace strad

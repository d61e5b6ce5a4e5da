// strad reference SCENE [--stride N] [--grid-spacing X] [--coarser-factor X] [settings]
// [--report FILE]: a converged frame-by-frame solution at every Nth frame on an evaluation
// grid, with its self-error (SPEC section 5).

#include <cmath>
#include <iostream>

#include "baseline/frame_by_frame.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "cli/solver_options.h"
#include "solver/analysis/reference_error.h"
#include "solver/report/reference_report.h"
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
  SolverSettings settings;
  int stride = kDefaultStride;
  double gridSpacing = kDefaultGridSpacing;
  double coarserFactor = kDefaultCoarserFactor;
};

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
  Reference r;
  r.scene = scene.name;
  r.sceneHash = scene.contentHash;
  r.animationFrames = scene.animation.frames;
  r.settings = resolveSettings(plan.settings, Mode::FrameByFrame, Placement(scene));
  checkCoarsestSettings(r.settings, plan.coarserFactor);
  r.gridSpacing = plan.gridSpacing;
  r.coarserSettings = coarsened(r.settings, plan.coarserFactor);
  r.coarsestSettings = coarsened(r.coarserSettings, plan.coarserFactor);
  std::vector<int> frames;
  for (int k = 0; k < scene.animation.frames; k += plan.stride) frames.push_back(k);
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

}  // namespace

int runReferenceCommand(const Arguments& arguments) {
  std::string scenePath, destination = "-";
  ReferencePlan plan;
  plan.settings.eps = kReferenceEps;
  plan.settings.minArea = kReferenceMinArea;
  CommandLine commandLine(
      "reference SCENE [--stride N] [--report FILE] [options]",
      "Solves every Nth frame of SCENE frame by frame at fine settings and writes a\n"
      "strad-reference/1 file: the leaf radiosity and its smooth reconstruction at those\n"
      "frames on an evaluation grid, and the self-error: the same frames solved at settings\n"
      "coarser by --coarser-factor (eps and min area times it) and by its square, judged\n"
      "against the reference (their differences over non-emitting faces, per frame), with the\n"
      "reference's own error estimated from them. `strad solve --reference` and `strad sweep`\n"
      "judge solutions against it.");
  commandLine.addPositional("SCENE", "the scene file (strad-scene/1 JSON)", &scenePath);
  addReportOption(commandLine, &destination);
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
                        "the self-error's solves multiply eps and min area by X and X^2 (> 1; "
                        "default " +
                            formatNumber(plan.coarserFactor) + ")",
                        [&plan](const std::string& v) {
                          plan.coarserFactor = parsePositiveNumber("--coarser-factor", v);
                          if (!(plan.coarserFactor > 1))
                            throw InputError("--coarser-factor", "must be > 1, got " + v);
                        });
  addSolverOptions(commandLine, &plan.settings);
  if (!commandLine.parse(arguments)) return 0;
  // --min-area-fraction replaces the default smallest area as --min-area does.
  if (plan.settings.given->count("min_area_fraction")) plan.settings.minArea = 0;
  // One line: some 400,000 numbers, which indentation would put one a line.
  solveAndReport(
      scenePath, plan.settings, destination, 0,
      [&plan](const Scene& scene, const ReportContext& context) {
        return referenceToJson(computeReference(scene, plan), context);
      },
      -1);
  return 0;
}

}  // namespace strad

#include "cli/solver_options.h"

#include <filesystem>
#include <memory>

#include "solver/hr/frame_windows.h"
#include "solver/hr/oracle.h"
#include "solver/scene/scene_loader.h"
#include "solver/util/atomic_file.h"
#include "solver/util/error.h"
#include "solver/util/memory_cap.h"
#include "solver/util/parallel.h"

namespace strad {

namespace {

// More worker threads than this are a typo: each takes a stack, and Embree and TBB fail to
// start two billion of them as running out of memory.
constexpr int kMaxThreads = 1024;

}  // namespace

std::string epsHelp() {
  return "refinement threshold, relative: a link is refined while the oracle's estimate of the "
         "error it makes in its receiver's radiosity exceeds X times the brightest face's "
         "radiosity times (1 - the largest reflectance), and so does the bound on what all its "
         "receiver's links bring together (docs/formulation.md, section 4)";
}

std::string oracleNames() {
  return commaList(knownOracleNames());
}

void addSolverOptions(CommandLine& commandLine, SolverSettings* settings) {
  addRefinementOptions(commandLine, settings);
  addConvergenceOptions(commandLine, settings);
}

std::string epsDefaultHelp() {
  return "frame by frame " + formatNumber(kFrameByFrameEps) + ", space-time " +
         formatNumber(kSpaceTimeEps) + " where something moves";
}

void addRefinementOptions(CommandLine& commandLine, SolverSettings* settings) {
  const std::string defaultEps = settings->eps ? formatNumber(*settings->eps) : epsDefaultHelp();
  commandLine.addOption("--eps", "X", epsHelp() + " (>= 0; default " + defaultEps + ")",
                        [settings](const std::string& v) {
                          settings->eps = parseNonNegativeNumber("--eps", v);
                          settings->given->insert("eps");
                        });
  // Either form of the smallest area, not both.
  const auto areaFlag = std::make_shared<std::string>();
  const auto oneAreaFlag = [areaFlag](const std::string& flag) {
    if (!areaFlag->empty()) throw InputError(flag, "not with " + *areaFlag + ": give one of them");
    *areaFlag = flag;
  };
  commandLine.addOption("--min-area", "X",
                        "smallest element area, m^2 (> 0; default: --min-area-fraction of the "
                        "scene's total area)",
                        [settings, oneAreaFlag](const std::string& v) {
                          oneAreaFlag("--min-area");
                          settings->minArea = parsePositiveNumber("--min-area", v);
                          settings->given->insert("min_area");
                        });
  commandLine.addOption(
      "--min-area-fraction", "F",
      "smallest element area as a fraction of the scene's total area, so that a scene refines "
      "alike at any scale (0 < F < 1; default " +
          formatNumber(settings->minAreaFraction) + ")",
      [settings, oneAreaFlag](const std::string& v) {
        oneAreaFlag("--min-area-fraction");
        settings->minAreaFraction = parsePositiveNumber("--min-area-fraction", v);
        settings->given->insert("min_area_fraction");
        if (settings->minAreaFraction >= 1)
          throw InputError("--min-area-fraction", "must be < 1, got " + v);
      });
  commandLine.addOption(
      "--oracle", "NAME",
      "refinement oracle (one of: " + oracleNames() + "; default " + settings->oracle + ")",
      [settings](const std::string& v) {
        settings->oracle = parseChoice("--oracle", v, knownOracleNames());
        settings->given->insert("oracle");
      });
  commandLine.addOption(
      "--time-basis", "NAME",
      "how a space-time element's radiosity may change over its frames: constant, or linear (a "
      "mean and a slope; docs/formulation.md, section 8) (default linear in space-time where "
      "something moves relative to something else, else constant)",
      [settings](const std::string& v) {
        settings->timeBasis = *timeBasisNamed(parseChoice("--time-basis", v, timeBasisNames()));
        settings->given->insert("time_basis");
      });
  commandLine.addOption(
      "--clustering", "NAME",
      "off: links start between every pair of faces that may see each other; oriented: one link "
      "at the top of a tree of clusters over the faces, refined down it where the error asks "
      "(docs/formulation.md, section 9) (default " +
          std::string(clusteringName(settings->clustering)) + ")",
      [settings](const std::string& v) {
        settings->clustering = *clusteringNamed(parseChoice("--clustering", v, clusteringNames()));
        settings->given->insert("clustering");
      });
  commandLine.addOption(
      "--memo-budget", "BYTES",
      "the bytes the frame sample memo may hold (suffix K, M or G; 0 for no memo): it saves "
      "form factors and rays where links are split in time, never changes a radiosity (default " +
          formatBytes(settings->memoBudgetBytes) + ")",
      [settings](const std::string& v) {
        settings->memoBudgetBytes = v == "0" ? 0 : parseByteCount("--memo-budget", v);
        settings->given->insert("memo_budget");
      });
  commandLine.addOption(
      "--window-frames", "N",
      "space-time: solve the animation as consecutive windows of at most N frames, each a "
      "hierarchy of its own freed before the next, so that memory follows the window; 0 for "
      "the whole animation in one (default: windows of " +
          std::to_string(kLongAnimationWindow) + " frames for an animation of more than " +
          std::to_string(kLongAnimationFrames) + ", else 0)",
      [settings](const std::string& v) {
        settings->windowFrames = parseInteger("--window-frames", v, 0);
        settings->given->insert("window_frames");
      });
}

void addConvergenceOptions(CommandLine& commandLine, SolverSettings* settings) {
  settings->maxMemoryBytes = defaultMemoryCap();
  commandLine.addOption(
      "--max-memory", "BYTES",
      "stop with exit 3 when the hierarchy's elements and links, the estimated visibility "
      "structures, an evaluation grid or rendered images (estimated before they are made) or "
      "the process's resident set reach BYTES (suffix K, M or G for KiB, MiB, "
      "GiB; default 80 % of physical memory, here " +
          formatBytes(settings->maxMemoryBytes) + ")",
      [settings](const std::string& v) {
        settings->maxMemoryBytes = parseByteCount("--max-memory", v);
      });
  commandLine.addOption(
      "--threads", "N",
      "worker threads, 0 for all cores; every count gives the same numbers, only the time "
      "changes (0 to " +
          std::to_string(kMaxThreads) + "; default " + std::to_string(settings->threads) + ")",
      [settings](const std::string& v) {
        settings->threads = parseInteger("--threads", v, 0, kMaxThreads);
        settings->given->insert("threads");
      });
  commandLine.addOption("--tolerance", "X",
                        "converged, in an iteration that refined nothing, when the radiosity "
                        "change still to come (the last change, or the tail of the geometric "
                        "series its decay implies, whichever is larger), relative to the largest "
                        "radiosity, is below X (> 0; default " +
                            formatNumber(settings->tolerance) + ")",
                        [settings](const std::string& v) {
                          settings->tolerance = parsePositiveNumber("--tolerance", v);
                          settings->given->insert("tolerance");
                        });
  commandLine.addOption("--max-iterations", "N",
                        "stop after N iterations even if not converged (>= 1; default " +
                            std::to_string(settings->maxIterations) + ")",
                        [settings](const std::string& v) {
                          settings->maxIterations = parseInteger("--max-iterations", v, 1);
                          settings->given->insert("max_iterations");
                        });
  commandLine.addOption(
      "--rays", "N",
      "shadow rays per link for visibility, the first N points of a 4D Sobol' set (1 to " +
          std::to_string(kMaxRaysPerLink) + "; default " + std::to_string(settings->raysPerLink) +
          ")",
      [settings](const std::string& v) {
        settings->raysPerLink = parseInteger("--rays", v, 1, kMaxRaysPerLink);
        settings->given->insert("rays_per_link");
      });
  commandLine.addOption("--quadrature-order", "N",
                        "receiver points per side for a link's form factor (1 to " +
                            std::to_string(kMaxQuadratureOrder) + "; default " +
                            std::to_string(settings->quadratureOrder) + ")",
                        [settings](const std::string& v) {
                          settings->quadratureOrder =
                              parseInteger("--quadrature-order", v, 1, kMaxQuadratureOrder);
                          settings->given->insert("quadrature_order");
                        });
}

void addModeOption(CommandLine& commandLine, std::optional<Mode>* mode) {
  commandLine.addOption("--mode", "MODE",
                        "static (frame by frame) or spacetime (one space-time hierarchy)",
                        [mode](const std::string& v) { *mode = parseMode("--mode", v); });
}

Mode parseMode(const std::string& flag, const std::string& text) {
  return *modeNamed(parseChoice(flag, text, modeNames()));
}

namespace {

// From kUncheckedEstimateBytes on (memory_cap.h), as the inputs.
void checkObjectRadiosityMemory(const Scene& scene, const SolverSettings& settings,
                                int reportedSolutions) {
  const uint64_t bytes = estimatedObjectRadiosityBytes(scene, reportedSolutions);
  if (bytes < kUncheckedEstimateBytes) return;
  enforceMemoryCap(settings.maxMemoryBytes, bytes,
                   "the radiosity of " + std::to_string(scene.objects.size()) + " objects at " +
                       std::to_string(scene.animation.frames) +
                       " frames, solved and reported (estimated)");
}

}  // namespace

void solveAndReport(const std::string& scenePath, const SolverSettings& settings,
                    const std::string& destination, int reportedSolutions,
                    const ReportMaker& makeReport, int indent) {
  checkReportDestination(destination);
  const RunInfo run = collectRunInfo();
  const Scene scene = loadScene(scenePath, settings.maxMemoryBytes);
  if (destination != "-") checkNotAnInput(destination, scene.sourceFiles);
  checkObjectRadiosityMemory(scene, settings, reportedSolutions);
  const ThreadLimit threads(settings.threads);
  writeReport(makeReport(scene, {scenePath, run}), destination, indent);
}

void addReferenceOption(CommandLine& commandLine, std::string* path, const std::string& help) {
  commandLine.addOption("--reference", "FILE", help, [path](const std::string& v) {
    if (v.empty()) throw InputError("--reference", "empty file name");
    *path = v;
  });
}

void refuseInputAsReport(const std::string& destination, const std::vector<std::string>& inputs) {
  if (destination != "-") checkNotAnInput(destination, {inputs.begin(), inputs.end()});
}

void addReportOption(CommandLine& commandLine, std::string* destination) {
  commandLine.addOption("--report", "FILE",
                        "write the report to FILE, written whole or not at all; - for stdout "
                        "(default " +
                            *destination + ")",
                        [destination](const std::string& v) {
                          if (v.empty()) throw InputError("--report", "empty file name");
                          *destination = v;
                        });
}

}  // namespace strad

// Refinement and convergence settings shared by both modes (SPEC section 2: --eps, --min-area,
// --oracle; --threads).
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "solver/hr/clustering.h"
#include "solver/hr/mode.h"
#include "solver/hr/time_basis.h"
#include "solver/util/sampling.h"

namespace strad {

// Shadow rays per link: any count up to the Sobol' points the oracle draws them from.
inline constexpr int kMaxRaysPerLink = kSobolPoints;
// The largest Gauss-Legendre rule form_factor.cpp holds.
inline constexpr int kMaxQuadratureOrder = 16;

// Each mode's default eps, chosen by the sweeps at equal error (docs/oracles.md, "Each mode's
// default eps"). Frame by frame's gives ACTOR and LIGHT frames of the size of SPLASH-2's
// reference HR problem (about 15,000 elements and 170,000 links). Space-time's, for a scene
// where something moves, is the largest swept eps at which space-time is no farther from the
// reference than frame by frame at its default, on every swept scene: its links and leaves
// answer many frames with one value, so the same eps leaves it farther.
// The frame sample memo's default budget: over 4 times the largest the built-in scenes reach
// (LIGHT at the defaults, 57.5 MB), for what a longer or finer solve may keep.
inline constexpr uint64_t kDefaultMemoBudget = uint64_t(256) << 20;
inline constexpr double kFrameByFrameEps = 0.001;
inline constexpr double kSpaceTimeEps = 0.0005;

struct SolverSettings {
  // A link is refined when the error it makes in its receiver's radiosity exceeds eps times
  // the brightest face's radiosity (the largest channel of a face's mean over the window; the
  // largest emission before the first gather) times (1 - the largest reflectance): errors are
  // amplified by about 1 / (1 - rho) through later bounces. Unset, resolveSettings gives the
  // mode's default.
  std::optional<double> eps;
  // No element smaller than minArea (m^2) is made. 0 derives it from the scene:
  // minAreaFraction of the scene's total area, so that the same scene at any scale refines
  // alike (the default: 0.004 m^2 on ACTOR, about SPLASH-2's problem size a frame).
  double minArea = 0;
  double minAreaFraction = 2.1e-5;
  std::string oracle = "bf";
  int threads = 0;  // 0: all cores; every count gives the same numbers
  // Converged when the remaining change of the radiosity, estimated from the geometric decay
  // of successive changes, is below this fraction of the largest radiosity, in an iteration
  // that refined nothing.
  double tolerance = 1e-4;
  int maxIterations = 5000;
  int raysPerLink = 16;     // shadow rays per link (stratified, deterministic jitter)
  int quadratureOrder = 3;  // receiver points per side for a link's form factor, at most 16
  int timeSamples = 4;      // frames sampled per link where its form factor may vary in time
  // How an element's radiosity may change over its frames (hr/time_basis.h): constant, or a
  // mean and a slope. Only space-time elements of more than one frame can tell them apart.
  // Unset: the mode's default (resolveSettings, defaultTimeBasis).
  std::optional<TimeBasis> timeBasis;
  // Whether links start at the top of a tree of clusters over the faces (hr/cluster_tree.h),
  // or between every pair of faces that may see each other.
  Clustering clustering = Clustering::Off;
  // The bytes the frame sample memo (hr/frame_sample_memo.h) may hold between blocks of
  // estimates: 0 for no memo. It changes the work (form factors and rays computed again), never
  // the radiosities.
  uint64_t memoBudgetBytes = kDefaultMemoBudget;
  // Space-time only: frames per window (hr/frame_windows.h), the animation solved as
  // consecutive windows of at most this many frames, each a space-time solve of its own, so
  // that memory follows the window rather than the animation. 0: the whole animation in one.
  int windowFrames = 0;
  // The memory cap (util/memory_cap.h), checked once per refinement round and before the
  // visibility structures are built; 0 for none. Not a report setting: it changes whether a
  // run ends, never its numbers.
  uint64_t maxMemoryBytes = 0;
  // The report keys of the settings the user gave (forEachField's); the others took their
  // defaults. None where that is not known (a report written before it was recorded).
  std::optional<std::set<std::string>> given = std::set<std::string>{};
};

class Placement;

// The settings a run of `mode` takes on the scene placed by `placement`, resolved once for the
// solver, the oracle and the report: eps the one given, else the mode's default; minArea and
// minAreaFraction both set, the one given and the other derived from the scene's total area.
// Space-time's default eps is kSpaceTimeEps where something moves relative to something else,
// and its default time basis linear (defaultTimeBasis),
// and its window then the one resolvedWindowFrames gives (hr/frame_windows.h); frame by frame
// keeps the window given, which it does not read. With no relative motion nothing splits in
// time, the hierarchy is a frame's and so is its error at any eps: space-time takes frame by
// frame's eps and one window, and costs what a frame costs.
SolverSettings resolveSettings(const SolverSettings& given, Mode mode, const Placement& placement);

// The time basis a run of `mode` takes when none is given: linear in space-time where something
// moves relative to something else (docs/oracles.md, "The time basis": closer to the reference,
// with less flicker, on every swept scene); constant otherwise, where every element holds one
// frame (frame by frame) or nothing splits in time (nothing moves), and a slope is only cost.
TimeBasis defaultTimeBasis(Mode mode, const Placement& placement);

// The report keys of the settings that took their defaults (none given): the built-in value, the
// mode's eps, or a value derived from one (min_area from the default min_area_fraction). Empty
// when settings.given is not known.
std::vector<std::string> defaultSettingKeys(const SolverSettings& settings);

// Calls visit(key, s.member...) for each member of one or more SolverSettings, by its report
// key (SPEC section 3).
template <typename Visit, typename... S>
void forEachField(Visit&& visit,
                  S&... s) requires(std::is_same_v<std::remove_const_t<S>, SolverSettings>&&...) {
  visit("eps", s.eps...);
  visit("min_area", s.minArea...);
  visit("min_area_fraction", s.minAreaFraction...);
  visit("oracle", s.oracle...);
  visit("threads", s.threads...);
  visit("tolerance", s.tolerance...);
  visit("max_iterations", s.maxIterations...);
  visit("rays_per_link", s.raysPerLink...);
  visit("quadrature_order", s.quadratureOrder...);
  visit("time_samples", s.timeSamples...);
  visit("time_basis", s.timeBasis...);
  visit("clustering", s.clustering...);
  visit("window_frames", s.windowFrames...);
  visit("memo_budget", s.memoBudgetBytes...);
}

}  // namespace strad

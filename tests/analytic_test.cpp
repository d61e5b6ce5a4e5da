// Every analytic scene with its exact answer, stored once, crossed with each mode and each
// oracle (pbrt-v4's integrator tests are the model): the solution must be within a tolerance
// that follows from the refinement settings.
#include <algorithm>
#include <catch2/catch.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "baseline/frame_by_frame.h"
#include "baseline/solve.h"
#include "tests/support.h"

using namespace strad;

namespace {

// An exact answer: its value in every channel, the frames it holds at and its own uncertainty
// (absolute: 0 for a closed form, else the quadrature's or Monte Carlo's error that the scene's
// description states).
struct Truth {
  double value;
  double uncertainty = 0;
  std::function<bool(int frame)> holds = [](int) { return true; };
};

struct AnalyticCase {
  std::string scene;                 // scenes/analytic/NAME.json
  std::vector<std::string> objects;  // whose area-weighted mean radiosity is known
  std::vector<Truth> truths;         // at most one holds at a frame
  // Refinement settings of the solves; none: each mode's defaults, as users run it.
  std::optional<double> eps, minArea;
  std::vector<Mode> modes{kModes.begin(), kModes.end()};
  int windowFrames = 0;  // space-time's windows (settings.windowFrames); 0: the whole animation
};

// blocker-crossing's description: F unshadowed (the parallel-rectangles formula); at frames 10 to
// 14, the blocker at the centre, F_b from a quadrature converged to 1e-8 (a uniform Monte Carlo
// of 200,000 point pairs agrees within its standard error, 0.0003).
const Truth kClear{0.199825, 0, [](int k) { return k < 10 || k > 14; }};
const Truth kShadowed{0.1260452, 1e-8, [](int k) { return k >= 10 && k <= 14; }};
// Windows of blocker-crossing's 40 frames with a seam inside its shadow (frames 10 to 14).
constexpr int kSeamWindow = 7;

// The exact values come from the scenes' descriptions (scripts/scenegen/analytic.py computes
// them from the closed forms: parallel and perpendicular rectangles, E / (1 - rho); the hinged
// squares' from a quadrature converged to 1e-7; the shadow's as above). The squares hinged at
// 0.01 degrees are a known limit, tested apart below.
const std::vector<AnalyticCase>& analyticCases() {
  static const std::vector<AnalyticCase> cases = {
      {"parallel-squares", {"receiver_square"}, {{0.199825}}, 1e-4, 1e-3},
      {"parallel-squares-2x2", {"receiver_square"}, {{0.415253}}, 1e-4, 1e-3},
      {"perpendicular-squares", {"receiver_square"}, {{0.200044}}, 1e-4, 1e-4},
      // Grazing: squares sharing an edge at 1 degree.
      {"hinged-squares-1", {"receiver_square"}, {{0.9829974}}, 1e-4, 1e-3},
      {"furnace-0.5", {"furnace_box"}, {{2.0}}, 1e-3, 4e-3},
      {"furnace-0.9", {"furnace_box"}, {{10.0}}, 1e-3, 1e-2},
      {"furnace-0.99", {"furnace_box"}, {{100.0}}, 1e-3, 1e-2},
      {"furnace-0.999", {"furnace_box"}, {{1000.0}}, 1e-3, 4e-3},
      // At the defaults users run: a form factor, and the furnaces whatever the reflectance (the
      // threshold shrinks with 1 - rho, but in a closed box of one material every point gathers the
      // same light).
      {"parallel-squares", {"receiver_square"}, {{0.199825}}, std::nullopt, std::nullopt},
      {"furnace-0.5", {"furnace_box"}, {{2.0}}, std::nullopt, std::nullopt},
      {"furnace-0.9", {"furnace_box"}, {{10.0}}, std::nullopt, std::nullopt},
      {"furnace-0.99", {"furnace_box"}, {{100.0}}, std::nullopt, std::nullopt},
      {"furnace-0.999", {"furnace_box"}, {{1000.0}}, std::nullopt, std::nullopt},
      // The largest radiosity the loader accepts solves to finite numbers, and exactly.
      {"furnace-largest", {"furnace_box"}, {{1e30}}, 1e-3, 4e-3},
      // The blocker is clear of the squares but at frames 10 to 14.
      {"blocker-crossing", {"receiver_square"}, {kClear}, 2e-4, 4e-3},
      // Its every frame in space-time, where one link may span the blocker's coming and going: at
      // the defaults (eps 0.0005 where something moves) the shadow within 3.3 % (each link's
      // eps x E is 0.8 % of the shadow's light) and the frames beside it (9, 15 to 19), where a
      // ghost of the shadow would show, within 2.1 %; at eps 0.002 within 12.8 % and 8.1 %.
      {"blocker-crossing",
       {"receiver_square"},
       {kClear, kShadowed},
       std::nullopt,
       std::nullopt,
       {Mode::SpaceTime}},
      {"blocker-crossing",
       {"receiver_square"},
       {kClear, kShadowed},
       0.002,
       std::nullopt,
       {Mode::SpaceTime}},
      // In windows of at most 7 frames ([0, 6), [6, 13), [13, 20) ...): a seam at frame 13 cuts
      // the shadow, one at 6 and one at 20 lie beside it, and each window is a solve of its own.
      {"blocker-crossing",
       {"receiver_square"},
       {kClear, kShadowed},
       std::nullopt,
       std::nullopt,
       {Mode::SpaceTime},
       kSeamWindow},
  };
  return cases;
}

// The refinement stops once a link's error in its receiver is below eps times the brightest
// radiosity times (1 - the largest reflectance), and the bounces that follow multiply it by
// 1 / (1 - rho) at most: each link leaves an error of eps times the brightest radiosity. The
// estimate is of the form factor's spread, which bounds the error of its mean several times
// over, so a few such errors per receiver are allowed; relative to the exact answer, with a
// floor for the quadrature's own error, and the exact answer's own uncertainty. In a closed
// scene the quadrature's row sums, within about 1e-5 of 1 at these element sizes, come back at
// every bounce: a row-sum error d becomes rho d / (1 - rho) in B. eps is the one the solve ran
// with: the case's, or the mode's default.
double toleranceFor(const Truth& truth, double eps, const Scene& scene) {
  double brightest = 0, rho = 0;
  for (const Material& m : scene.materials) {
    brightest = std::max(brightest, maxComponent(m.emission));
    rho = std::max(rho, maxComponent(m.reflectance));
  }
  constexpr double kLinkErrors = 4, kQuadratureFloor = 1e-3, kRowSumError = 1e-5;
  return kQuadratureFloor + kLinkErrors * eps * brightest / truth.value +
         kRowSumError * rho / (1 - rho) + truth.uncertainty / truth.value;
}

// At each mode's defaults, for checkAnalyticCase.
const std::optional<double> kDefaults;

// The case of `sceneName` at `eps` (kDefaults: at the defaults) solved in its modes with each of
// `oracles`, checked at every frame one of its truths holds at.
void checkAnalyticCase(const std::string& sceneName, std::optional<double> eps,
                       const std::vector<std::string>& oracles = knownOracleNames(),
                       int windowFrames = 0) {
  const auto& cases = analyticCases();
  const auto c = std::find_if(cases.begin(), cases.end(), [&](const AnalyticCase& a) {
    return a.scene == sceneName && a.eps == eps && a.windowFrames == windowFrames;
  });
  REQUIRE(c != cases.end());
  const Scene scene = test::analyticScene(c->scene);
  for (Mode mode : c->modes)
    for (const std::string& oracle : oracles) {
      SolverSettings settings;
      settings.eps = c->eps;
      settings.minArea = c->minArea.value_or(0.0);
      settings.oracle = oracle;
      if (c->windowFrames != 0) {
        settings.windowFrames = c->windowFrames;
        settings.given->insert("window_frames");
      }
      const SolveSetup setup(scene, settings);
      const Solution solution = solve(setup, mode);
      INFO(mode << ", " << oracle << ", eps " << setup.settings(mode).eps.value() << ", windows of "
                << setup.settings(mode).windowFrames);
      REQUIRE(solution.frames == scene.animation.frames);
      // Every listed object is found, and checked at every frame a truth holds at.
      int heldFrames = 0, checked = 0;
      for (int k = 0; k < solution.frames; ++k)
        for (const Truth& truth : c->truths) heldFrames += truth.holds(k);
      for (const std::string& name : c->objects) {
        const auto o = std::find_if(solution.objects.begin(), solution.objects.end(),
                                    [&](const ObjectRadiosity& r) { return r.name == name; });
        INFO("object " << name);
        REQUIRE(o != solution.objects.end());
        REQUIRE(o->perFrame.size() == size_t(solution.frames));
        for (int k = 0; k < solution.frames; ++k)
          for (const Truth& truth : c->truths) {
            if (!truth.holds(k)) continue;
            const double tolerance = toleranceFor(truth, setup.settings(mode).eps.value(), scene);
            INFO("frame " << k << ", exact " << truth.value << ", tolerance " << tolerance);
            for (int channel = 0; channel < 3; ++channel)
              CHECK(o->perFrame[k][channel] == Approx(truth.value).epsilon(tolerance));
            ++checked;
          }
      }
      CHECK(heldFrames > 0);
      CHECK(checked == int(c->objects.size()) * heldFrames);
    }
}

}  // namespace

// One test case a scene, so that ctest runs them side by side.
TEST_CASE("analytic: parallel squares", "[analytic]") {
  checkAnalyticCase("parallel-squares", 1e-4);
}
TEST_CASE("analytic: parallel 2x2 squares", "[analytic]") {
  checkAnalyticCase("parallel-squares-2x2", 1e-4);
}
TEST_CASE("analytic: perpendicular squares", "[analytic]") {
  checkAnalyticCase("perpendicular-squares", 1e-4);
}
TEST_CASE("analytic: squares hinged at 1 degree", "[analytic]") {
  checkAnalyticCase("hinged-squares-1", 1e-4);
}
TEST_CASE("analytic: furnace at rho 0.5", "[analytic]") {
  checkAnalyticCase("furnace-0.5", 1e-3);
}
TEST_CASE("analytic: furnace at rho 0.9", "[analytic]") {
  checkAnalyticCase("furnace-0.9", 1e-3);
}
TEST_CASE("analytic: furnace at rho 0.99", "[analytic]") {
  checkAnalyticCase("furnace-0.99", 1e-3);
}
TEST_CASE("analytic: furnace at rho 0.999", "[analytic]") {
  checkAnalyticCase("furnace-0.999", 1e-3);
}
TEST_CASE("analytic: parallel squares at the defaults", "[analytic]") {
  checkAnalyticCase("parallel-squares", kDefaults);
}
TEST_CASE("analytic: furnaces from rho 0.5 to 0.999 at the defaults", "[analytic]") {
  for (const char* name : {"furnace-0.5", "furnace-0.9", "furnace-0.99", "furnace-0.999"}) {
    INFO(name);
    checkAnalyticCase(name, kDefaults);
  }
}
TEST_CASE("analytic: furnace at the largest accepted radiosity", "[analytic]") {
  checkAnalyticCase("furnace-largest", 1e-3);
}
TEST_CASE("analytic: unshadowed frames of the crossing blocker", "[analytic]") {
  checkAnalyticCase("blocker-crossing", 2e-4);
}
// bf-receiver refines far more than the others here (90 s at the defaults on 2 threads, where
// the rest take 17 s together): a test case of its own, so that ctest runs it beside the others.
TEST_CASE("analytic: the crossing blocker's every frame in space-time at the defaults",
          "[analytic]") {
  std::vector<std::string> oracles = knownOracleNames();
  std::erase(oracles, "bf-receiver");
  checkAnalyticCase("blocker-crossing", kDefaults, oracles);
}
TEST_CASE(
    "analytic: the crossing blocker's every frame in space-time at the defaults with bf-receiver",
    "[analytic]") {
  checkAnalyticCase("blocker-crossing", kDefaults, {"bf-receiver"});
}
TEST_CASE("analytic: the crossing blocker's every frame in space-time at eps 0.002", "[analytic]") {
  // Coarser, the links that span the blocker's frames leave a ghost of its shadow beside them
  // (frames 9 and 15 to 19). bf-receiver, which judges a link against its dim receiver, refines
  // the squares to 6.9M links at this eps (65 s) and leaves no ghost: it is checked at the
  // defaults only.
  std::vector<std::string> oracles = knownOracleNames();
  std::erase(oracles, "bf-receiver");
  checkAnalyticCase("blocker-crossing", 0.002, oracles);
}

TEST_CASE(
    "analytic: the crossing blocker's every frame in space-time windows, a seam in its "
    "shadow",
    "[analytic]") {
  checkAnalyticCase("blocker-crossing", kDefaults, {"bf", "bf-uniform"}, kSeamWindow);
}
TEST_CASE("analytic: windows and the whole animation agree where a seam cuts the shadow",
          "[analytic]") {
  // Each within what eps allows of the truth, so within twice that of each other.
  const Scene scene = test::analyticScene("blocker-crossing");
  SolverSettings whole, windowed;
  windowed.windowFrames = kSeamWindow;
  windowed.given->insert("window_frames");
  const SolveSetup wholeSetup(scene, whole), windowedSetup(scene, windowed);
  REQUIRE(windowedSetup.settings(Mode::SpaceTime).windowFrames == kSeamWindow);
  REQUIRE(wholeSetup.settings(Mode::SpaceTime).windowFrames == 0);
  const Solution a = solveSpaceTime(wholeSetup), b = solveSpaceTime(windowedSetup);
  const double eps = wholeSetup.settings(Mode::SpaceTime).eps.value();
  REQUIRE(a.frames == b.frames);
  REQUIRE(a.objects[1].name == "receiver_square");
  for (int k = 0; k < a.frames; ++k) {
    const Truth& truth = kShadowed.holds(k) ? kShadowed : kClear;
    const double allowed = 2 * toleranceFor(truth, eps, scene) * truth.value;
    INFO("frame " << k << ", allowed " << allowed);
    CHECK(std::abs(a.objects[1].perFrame[k].x - b.objects[1].perFrame[k].x) <= allowed);
  }
}

TEST_CASE("analytic: the crossing blocker's shadow converges with the rays per link",
          "[analytic]") {
  // Frame 12 (the blocker at the centre) solved alone at eps 1e-4, with 64 rays per link: within
  // the table's tolerance for eps 1e-4, 0.73 % of F_b. At the default 16 rays the shadow
  // converges with eps to about 1.4 % under F_b instead (docs/known-limits.md), for every oracle.
  const Scene scene = test::analyticScene("blocker-crossing");
  SolverSettings settings;
  settings.eps = 1e-4;
  settings.raysPerLink = 64;
  const SolveSetup setup(scene, settings);
  const auto solver = solveOneFrame(setup, 12);
  REQUIRE(solver->converged());
  const double tolerance = toleranceFor(kShadowed, 1e-4, scene);
  INFO("tolerance " << tolerance);
  CHECK(solver->objectRadiosity(12)[1].x == Approx(kShadowed.value).epsilon(tolerance));
}

TEST_CASE("analytic: squares hinged at 0.01 degrees stay within their deficit as a known limit",
          "[analytic]") {
  // Exact F = 0.9998251 (the scene's description, a graded quadrature converged to 1e-7). Its
  // deficit, 1 - F = 1.749e-4, about the angle in radians, lies 96 % within 10 theta of the
  // receiver's far edge and ends, where the point form factor falls to about 1/2. Gauss points
  // never come so near (the outermost of the default 3 per side is 11 % of the element in from
  // its edge): at the 3 x 3 points over the squares the point form factor is within 1e-6 of 1,
  // their mean 1 - 2.8e-7, so the spread the oracle sees is under every threshold and the solve
  // keeps its one initial link at any eps, min area and oracle, at 0.9999997
  // (docs/known-limits.md). The table's tolerance, 0.18 % at eps 1e-4, cannot tell that from F
  // or from 1, and none the method can meet here could: this test holds what the method does
  // give. Its samples lie between F and 1 and its weights sum to 1, so B is within the deficit
  // of the exact value, plus single precision's rounding of B near 1 (1e-6, some ulps).
  constexpr double kExact = 0.9998251, kDeficit = 1 - kExact, kRounding = 1e-6;
  const Scene scene = test::analyticScene("hinged-squares-0.01");
  for (const bool atDefaults : {false, true})
    for (Mode mode : kModes)
      for (const std::string& oracle : knownOracleNames()) {
        SolverSettings settings;
        if (!atDefaults) {
          settings.eps = 1e-4;
          settings.minArea = 1e-3;
        }
        settings.oracle = oracle;
        const Solution solution = solve(SolveSetup(scene, settings), mode);
        INFO(mode << ", " << oracle << (atDefaults ? ", at the defaults" : ", eps 1e-4"));
        const double b = solution.objects[1].perFrame[0].x;
        CHECK(std::abs(b - kExact) <= kDeficit + kRounding);
        CHECK(b <= 1 + kRounding);  // a form factor above 1 is wrong at any angle
      }
}

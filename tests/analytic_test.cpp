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

struct AnalyticCase {
  std::string scene;                 // scenes/analytic/NAME.json
  std::vector<std::string> objects;  // whose area-weighted mean radiosity is known
  double exact;                      // in every channel, at the frames that `holds` accepts
  // Refinement settings of the solves; none: each mode's defaults, as users run it.
  std::optional<double> eps, minArea;
  std::function<bool(int frame)> holds = [](int) { return true; };
};

// The exact values come from the scenes' descriptions (scripts/scenegen/analytic.py computes
// them from the closed forms: parallel and perpendicular rectangles, E / (1 - rho); the hinged
// squares' from a quadrature converged to 1e-7).
const std::vector<AnalyticCase>& analyticCases() {
  static const std::vector<AnalyticCase> cases = {
      {"parallel-squares", {"receiver_square"}, 0.199825, 1e-4, 1e-3},
      {"parallel-squares-2x2", {"receiver_square"}, 0.415253, 1e-4, 1e-3},
      {"perpendicular-squares", {"receiver_square"}, 0.200044, 1e-4, 1e-4},
      // Grazing: squares sharing an edge at 1 and at 0.01 degrees.
      {"hinged-squares-1", {"receiver_square"}, 0.9829972, 1e-4, 1e-3},
      {"hinged-squares-0.01", {"receiver_square"}, 0.9998255, 1e-4, 1e-3},
      {"furnace-0.5", {"furnace_box"}, 2.0, 1e-3, 4e-3},
      {"furnace-0.9", {"furnace_box"}, 10.0, 1e-3, 1e-2},
      {"furnace-0.99", {"furnace_box"}, 100.0, 1e-3, 1e-2},
      {"furnace-0.999", {"furnace_box"}, 1000.0, 1e-3, 4e-3},
      // At the defaults users run: a form factor, and the furnaces whatever the reflectance (the
      // threshold shrinks with 1 - rho, but in a closed box of one material every point gathers the
      // same light).
      {"parallel-squares", {"receiver_square"}, 0.199825, std::nullopt, std::nullopt},
      {"furnace-0.5", {"furnace_box"}, 2.0, std::nullopt, std::nullopt},
      {"furnace-0.9", {"furnace_box"}, 10.0, std::nullopt, std::nullopt},
      {"furnace-0.99", {"furnace_box"}, 100.0, std::nullopt, std::nullopt},
      {"furnace-0.999", {"furnace_box"}, 1000.0, std::nullopt, std::nullopt},
      // The largest radiosity the loader accepts solves to finite numbers, and exactly.
      {"furnace-largest", {"furnace_box"}, 1e30, 1e-3, 4e-3},
      // The blocker is clear of the squares but at frames 10 to 14.
      {"blocker-crossing",
       {"receiver_square"},
       0.199825,
       2e-4,
       4e-3,
       [](int k) { return k < 10 || k > 14; }},
  };
  return cases;
}

// The refinement stops once a link's error in its receiver is below eps times the brightest
// radiosity times (1 - the largest reflectance), and the bounces that follow multiply it by
// 1 / (1 - rho) at most: each link leaves an error of eps times the brightest radiosity. The
// estimate is of the form factor's spread, which bounds the error of its mean several times
// over, so a few such errors per receiver are allowed; relative to the exact answer, with a
// floor for the quadrature's own error. In a closed scene the quadrature's row sums, within
// about 1e-5 of 1 at these element sizes, come back at every bounce: a row-sum error d becomes
// rho d / (1 - rho) in B.
double toleranceFor(const AnalyticCase& c, const Scene& scene) {
  double brightest = 0, rho = 0;
  for (const Material& m : scene.materials) {
    brightest = std::max(brightest, maxComponent(m.emission));
    rho = std::max(rho, maxComponent(m.reflectance));
  }
  constexpr double kLinkErrors = 4, kQuadratureFloor = 1e-3, kRowSumError = 1e-5;
  // The defaults' largest eps is frame by frame's.
  const double eps = c.eps.value_or(kFrameByFrameEps);
  return kQuadratureFloor + kLinkErrors * eps * brightest / c.exact +
         kRowSumError * rho / (1 - rho);
}

// The case of `scene` solved in both modes with every oracle, checked at every frame it holds:
// at the case's own settings, or at the defaults.
void checkAnalyticCase(const std::string& sceneName, bool atDefaults = false) {
  const auto& cases = analyticCases();
  const auto c = std::find_if(cases.begin(), cases.end(), [&](const AnalyticCase& a) {
    return a.scene == sceneName && a.eps.has_value() != atDefaults;
  });
  REQUIRE(c != cases.end());
  const Scene scene = test::analyticScene(c->scene);
  const double tolerance = toleranceFor(*c, scene);
  for (Mode mode : kModes)
    for (const std::string& oracle : knownOracleNames()) {
      SolverSettings settings;
      settings.eps = c->eps;
      settings.minArea = c->minArea.value_or(0.0);
      settings.oracle = oracle;
      const SolveSetup setup(scene, settings);
      const Solution solution = solve(setup, mode);
      INFO(mode << ", " << oracle);
      REQUIRE(solution.frames == scene.animation.frames);
      // Every listed object is found, and checked at every frame the case holds.
      int heldFrames = 0, checked = 0;
      for (int k = 0; k < solution.frames; ++k) heldFrames += c->holds(k);
      for (const std::string& name : c->objects) {
        const auto o = std::find_if(solution.objects.begin(), solution.objects.end(),
                                    [&](const ObjectRadiosity& r) { return r.name == name; });
        INFO("object " << name);
        REQUIRE(o != solution.objects.end());
        REQUIRE(o->perFrame.size() == size_t(solution.frames));
        for (int k = 0; k < solution.frames; ++k) {
          if (!c->holds(k)) continue;
          INFO("frame " << k << ", tolerance " << tolerance);
          for (int channel = 0; channel < 3; ++channel)
            CHECK(o->perFrame[k][channel] == Approx(c->exact).epsilon(tolerance));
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
  checkAnalyticCase("parallel-squares");
}
TEST_CASE("analytic: parallel 2x2 squares", "[analytic]") {
  checkAnalyticCase("parallel-squares-2x2");
}
TEST_CASE("analytic: perpendicular squares", "[analytic]") {
  checkAnalyticCase("perpendicular-squares");
}
TEST_CASE("analytic: squares hinged at 1 degree", "[analytic]") {
  checkAnalyticCase("hinged-squares-1");
}
TEST_CASE("analytic: squares hinged at 0.01 degrees", "[analytic]") {
  checkAnalyticCase("hinged-squares-0.01");
}
TEST_CASE("analytic: furnace at rho 0.5", "[analytic]") {
  checkAnalyticCase("furnace-0.5");
}
TEST_CASE("analytic: furnace at rho 0.9", "[analytic]") {
  checkAnalyticCase("furnace-0.9");
}
TEST_CASE("analytic: furnace at rho 0.99", "[analytic]") {
  checkAnalyticCase("furnace-0.99");
}
TEST_CASE("analytic: furnace at rho 0.999", "[analytic]") {
  checkAnalyticCase("furnace-0.999");
}
TEST_CASE("analytic: parallel squares at the defaults", "[analytic]") {
  checkAnalyticCase("parallel-squares", true);
}
TEST_CASE("analytic: furnaces from rho 0.5 to 0.999 at the defaults", "[analytic]") {
  for (const char* name : {"furnace-0.5", "furnace-0.9", "furnace-0.99", "furnace-0.999"}) {
    INFO(name);
    checkAnalyticCase(name, true);
  }
}
TEST_CASE("analytic: furnace at the largest accepted radiosity", "[analytic]") {
  checkAnalyticCase("furnace-largest");
}
TEST_CASE("analytic: unshadowed frames of the crossing blocker", "[analytic]") {
  checkAnalyticCase("blocker-crossing");
}

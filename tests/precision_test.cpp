// Single precision at the extremes of reflectance: a solve either answers within its tolerance or
// says it did not converge, and why. The exact answer is the furnace's B = E / (1 - rho).
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support.h"

namespace {

using strad::test::runStrad;
using strad::test::TempDir;

// A closed 1 m cube facing inward, one material: every point sees only the box.
std::string furnace(const std::string& reflectance) {
  return R"({"format": "strad-scene/1", "name": "furnace",
  "materials": {"m": {"reflectance": [)" +
         reflectance + "," + reflectance + "," + reflectance + R"(], "emission": [1, 1, 1]}},
  "objects": [{"name": "box", "material": "m",
    "shape": {"type": "box", "min": [0, 0, 0], "max": [1, 1, 1], "facing": "inward"}}]})";
}

nlohmann::json solveFurnace(const std::string& reflectance, const TempDir& dir) {
  strad::test::writeFile(dir / "furnace.json", furnace(reflectance));
  const strad::test::Run run = runStrad(
      "solve '" + (dir / "furnace.json").string() +
          "' --mode static --min-area 0.25 --threads 1 --report '" +
          (dir / "report.json").string() + "'",
      dir);
  REQUIRE(run.exitCode == 0);
  return nlohmann::json::parse(strad::test::readFile(dir / "report.json"));
}

double boxRadiosity(const nlohmann::json& report) {
  return report["objects"][0]["radiosity"][0][0].get<double>();
}

}  // namespace

TEST_CASE("at rho 0.9999999 a furnace is right within 1 % or reported as not converged",
          "[precision]") {
  TempDir dir;
  const nlohmann::json report = solveFurnace("0.9999999", dir);
  const double exact = 1 / (1 - 0.9999999);  // 1e7 W/m^2, past float's 2^23 where steps stall
  const bool right = std::abs(boxRadiosity(report) - exact) <= 0.01 * exact;
  INFO("B = " << boxRadiosity(report) << ", exact " << exact);
  CHECK((right || !report["converged"].get<bool>()));
  // Single precision cannot show the change --tolerance asks here: 1e-4 x 1e7 x 1e-7 = 1e-4
  // W/m^2 against a float step of 1 W/m^2 at 1e7. The solve must say so.
  CHECK_FALSE(report["converged"].get<bool>());
  CHECK(report["precision_limited"].get<bool>());
  const strad::test::Run warned =
      runStrad("solve '" + (dir / "furnace.json").string() +
                   "' --mode static --min-area 0.25 --threads 1 --report '" +
                   (dir / "again.json").string() + "'",
               dir);
  CHECK(warned.err.find("single precision") != std::string::npos);
}

TEST_CASE("at rho 0.5 the furnace converges within its tolerance, not limited by precision",
          "[precision]") {
  TempDir dir;
  const nlohmann::json report = solveFurnace("0.5", dir);
  CHECK(report["converged"].get<bool>());
  CHECK_FALSE(report["precision_limited"].get<bool>());
  // --tolerance 1e-4 of the largest radiosity, and the furnace's 1 % form factor budget.
  CHECK(boxRadiosity(report) == Approx(2.0).epsilon(0.01));
}

// strad reference and strad sweep from the outside (SPEC section 5): a reference is closer to
// the exact answer than the defaults, a sweep at the reference's own settings has no error,
// assembled runs equal solved ones, and bad input exits 2 naming the file or flag.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "solver/analysis/evaluation_grid.h"
#include "solver/report/reference_report.h"
#include "solver/report/sweep_report.h"
#include "solver/util/format.h"
#include "tests/cli_checks.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace strad;
using test::quoted;
using test::readJson;
using test::requireBadInput;
using test::requireSuccess;
using test::Run;
using test::TempDir;

namespace {

const std::string kSquares = test::sceneFile("analytic/parallel-squares.json");
const std::string kBlocker = test::sceneFile("analytic/blocker-passing.json");

// The point-to-parallel-square form factor under a receiver point 1 m above the unit emitter,
// as four rectangles with a corner under the point (Howell's catalogue, case B-3).
double pointFormFactor(double x, double z) {
  const auto corner = [](double a, double b) {
    const double ra = std::sqrt(1 + a * a), rb = std::sqrt(1 + b * b);
    return (a / ra * std::atan(b / ra) + b / rb * std::atan(a / rb)) / (2 * M_PI);
  };
  return corner(x, z) + corner(1 - x, z) + corner(x, 1 - z) + corner(1 - x, 1 - z);
}

// RMS over the receiver's grid points of a reference file's leaf values against the exact
// radiosity there, 0.5 * 2 * F(point) (the receiver quad maps (u, v) to x = 1 - v, z = u).
double receiverRmsAgainstExact(const fs::path& referencePath) {
  const Scene scene = test::analyticScene("parallel-squares");
  const Reference reference = readReference(JsonDocument(referencePath, kReferenceFormat), scene);
  const EvaluationGrid grid = EvaluationGrid::withSpacing(scene, reference.gridSpacing);
  double sum = 0;
  int count = 0;
  for (size_t i = 0; i < grid.points().size(); ++i) {
    const GridPoint& p = grid.points()[i];
    if (p.emits) continue;
    const double exact = pointFormFactor(1 - p.uv.y, p.uv.x);
    const double d = reference.samples.radiosity[0][i].x - exact;
    sum += d * d;
    ++count;
  }
  REQUIRE(count > 0);
  return std::sqrt(sum / count);
}

}  // namespace

TEST_CASE("strad reference and strad sweep describe their flags", "[reference]") {
  TempDir dir;
  const Run reference = requireSuccess("reference --help", dir);
  for (const char* flag : {"--stride", "--grid-spacing", "--coarser-factor", "--eps", "--report"})
    CHECK(reference.out.find(flag) != std::string::npos);
  const Run sweep = requireSuccess("sweep --help", dir);
  for (const char* flag : {"--reference", "--modes", "--eps", "--min-area", "--oracle",
                           "--error-levels", "--collect", "--threads"})
    CHECK(sweep.out.find(flag) != std::string::npos);
  const Run top = requireSuccess("--help", dir);
  CHECK(top.out.find("reference SCENE") != std::string::npos);
  CHECK(top.out.find("sweep SCENE") != std::string::npos);
}

TEST_CASE("on parallel squares a reference is closer to the exact radiosity than the defaults",
          "[reference]") {
  TempDir dir;
  const fs::path fine = dir / "reference.json", defaults = dir / "defaults.json";
  requireSuccess("reference '" + kSquares + "' --report " + quoted(fine), dir);
  // The defaults' own solution on the same grid: a "reference" at the default settings.
  requireSuccess(
      "reference '" + kSquares + "' --eps 0.001 --min-area 0.004 --report " + quoted(defaults),
      dir);
  const double fineError = receiverRmsAgainstExact(fine);
  const double defaultError = receiverRmsAgainstExact(defaults);
  INFO("reference " << fineError << ", defaults " << defaultError);
  CHECK(fineError < defaultError);
  const json reference = readJson(fine);
  CHECK(reference["format"] == "strad-reference/1");
  CHECK(reference["frames"] == json::array({0}));
  CHECK(reference["self_error"]["error"]["max_rel_rms"].get<double>() > 0);
}

TEST_CASE(
    "a sweep at the reference's own settings has no error, and assembled runs equal solved ones",
    "[reference]") {
  TempDir dir;
  const fs::path reference = dir / "reference.json";
  const std::string settings = " --eps 0.004 --min-area 0.02";
  requireSuccess(
      "reference '" + kBlocker + "' --stride 1" + settings + " --report " + quoted(reference), dir);

  const fs::path own = dir / "own.json";
  const test::Run ownRun =
      requireSuccess("sweep '" + kBlocker + "' --reference " + quoted(reference) +
                         " --modes static" + settings + " --report " + quoted(own),
                     dir);
  const json run = readJson(own)["runs"][0];
  CHECK(run["error"]["max_rel_rms"] == 0.0);
  // An error of 0 is within 2x of any self-error: the reference cannot judge that run.
  CHECK(ownRun.err.find("too coarse to judge it") != std::string::npos);
  CHECK(run["smooth_error"]["max_rel_rms"] == 0.0);
  CHECK(run["flicker"] == 0.0);

  // Two eps in each mode, solved by the sweep and by separate `solve --reference` runs.
  const fs::path swept = dir / "swept.json";
  const test::Run sweptRun =
      requireSuccess("sweep '" + kBlocker + "' --reference " + quoted(reference) +
                         " --eps 0.02,0.01 --min-area 0.02 --threads 1 --report " + quoted(swept),
                     dir);
  // Each run is warned of exactly when its error is within 2x of the reference's self-error.
  const double selfError = readJson(reference)["self_error"]["error"]["max_rel_rms"].get<double>();
  int judged = 0;
  const json sweptReport = readJson(swept);
  for (const json& r : sweptReport["runs"]) {
    const std::string label = r["mode"].get<std::string>() + " eps " +
                              formatNumber(r["settings"]["eps"].get<double>()) + " area ";
    INFO(label << " error " << r["error"]["max_rel_rms"] << " self-error " << selfError);
    const bool warned = sweptRun.err.find("the run " + label) != std::string::npos;
    CHECK(warned == (r["error"]["max_rel_rms"].get<double>() <= 2 * selfError));
    ++judged;
  }
  CHECK(judged == 4);
  std::string collect;
  for (const char* mode : {"static", "spacetime"})
    for (const char* eps : {"0.02", "0.01"}) {
      const fs::path report = dir / (std::string(mode) + "-" + eps + ".json");
      requireSuccess("solve '" + kBlocker + "' --mode " + mode + " --eps " + eps +
                         " --min-area 0.02 --threads 1 --reference " + quoted(reference) +
                         " --report " + quoted(report),
                     dir);
      collect += (collect.empty() ? "" : ",") + report.string();
    }
  const fs::path collected = dir / "collected.json";
  requireSuccess("sweep '" + kBlocker + "' --reference " + quoted(reference) + " --collect '" +
                     collect + "' --report " + quoted(collected),
                 dir);
  const json a = readJson(swept), b = readJson(collected);
  REQUIRE(a["runs"].size() == 4);
  REQUIRE(b["runs"].size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    INFO("run " << i);
    CHECK(a["runs"][i]["mode"] == b["runs"][i]["mode"]);
    CHECK(a["runs"][i]["settings"] == b["runs"][i]["settings"]);
    CHECK(a["runs"][i]["error"] == b["runs"][i]["error"]);
    CHECK(a["runs"][i]["smooth_error"] == b["runs"][i]["smooth_error"]);
    CHECK(a["runs"][i]["flicker"] == b["runs"][i]["flicker"]);
    CHECK(a["runs"][i]["counts"]["elements"] == b["runs"][i]["counts"]["elements"]);
  }
  CHECK(a["reference"]["self_error"] == b["reference"]["self_error"]);
  CHECK(a["equal_error_speedup"].size() == 2);  // no static default run: 5 % and 10 % only
}

TEST_CASE("sweep and solve --reference refuse bad input naming the file or flag", "[reference]") {
  TempDir dir;
  const fs::path reference = dir / "reference.json", squares = dir / "squares-reference.json";
  requireSuccess("reference '" + kBlocker + "' --stride 2 --eps 0.01 --min-area 0.05 --report " +
                     quoted(reference),
                 dir);
  requireSuccess(
      "reference '" + kSquares + "' --eps 0.01 --min-area 0.05 --report " + quoted(squares), dir);
  const std::string sweep = "sweep '" + kBlocker + "' --reference ";
  const std::string good = sweep + quoted(reference) + " --modes static --eps 0.05";

  SECTION("a reference of another scene") {
    requireBadInput(sweep + quoted(squares), squares.string() + ":/scene_hash", dir);
    requireBadInput("solve '" + kBlocker + "' --mode static --reference " + quoted(squares),
                    squares.string(), dir);
  }
  SECTION("a truncated reference") {
    const std::string text = test::readFile(reference);
    const fs::path cut = dir / "cut.json";
    test::writeFile(cut, text.substr(0, text.size() / 2));
    requireBadInput(sweep + quoted(cut), cut.string(), dir);
    // Valid JSON that lost a frame of radiosity.
    json shorter = readJson(reference);
    shorter["radiosity"].erase(shorter["radiosity"].size() - 1);
    test::writeFile(cut, shorter.dump());
    requireBadInput(sweep + quoted(cut), cut.string() + ":/radiosity", dir);
    json fewerPoints = readJson(reference);
    fewerPoints["smooth_radiosity"][0].erase(0);
    test::writeFile(cut, fewerPoints.dump());
    requireBadInput(sweep + quoted(cut), cut.string() + ":/smooth_radiosity/0", dir);
  }
  SECTION("malformed lists") {
    const std::string base = sweep + quoted(reference);
    for (const auto& [flag, list] :
         std::vector<std::pair<std::string, std::string>>{{"--eps", "0.1,,0.2"},
                                                          {"--eps", "0.1,"},
                                                          {"--eps", "x"},
                                                          {"--min-area", "0.1,0"},
                                                          {"--modes", "static,sideways"},
                                                          {"--oracle", "bf,nope"},
                                                          {"--error-levels", "0.05,-1"}})
      requireBadInput(base + " " + flag + " '" + list + "'", flag, dir);
    requireBadInput(base + " --eps=", "--eps", dir);
  }
  SECTION("a collected run of another scene or without accuracy") {
    const fs::path other = dir / "other.json";
    requireSuccess("solve '" + kSquares + "' --mode static --eps 0.05 --report " + quoted(other),
                   dir);
    requireBadInput(sweep + quoted(reference) + " --collect " + quoted(other),
                    other.string() + ":/scene_hash", dir);
    requireSuccess("solve '" + kBlocker + "' --mode static --eps 0.05 --report " + quoted(other),
                   dir);
    requireBadInput(sweep + quoted(reference) + " --collect " + quoted(other),
                    other.string() + ":/accuracy", dir);
    requireBadInput(good + " --collect " + quoted(other), "--modes", dir);
  }
  SECTION("a report over the reference or a collected run") {
    requireBadInput(good + " --report " + quoted(reference), reference.string(), dir);
    requireBadInput("solve '" + kBlocker + "' --mode static --reference " + quoted(reference) +
                        " --report " + quoted(reference),
                    reference.string(), dir);
    CHECK(readJson(reference)["format"] == "strad-reference/1");
  }
  SECTION("no reference") {
    requireBadInput("sweep '" + kBlocker + "' --eps 0.05", "--reference", dir);
  }
}

TEST_CASE("a path-traced reference judges solutions and cross-checks a solved one", "[reference]") {
  TempDir dir;
  const fs::path traced = dir / "traced.json", solved = dir / "solved.json";
  requireSuccess("reference '" + kSquares + "' --report " + quoted(solved), dir);
  requireSuccess("reference '" + kSquares + "' --method path-tracing --cross-check " +
                     quoted(solved) + " --report " + quoted(traced),
                 dir);
  const json reference = readJson(traced);
  CHECK(reference["method"] == "path-tracing");
  CHECK(reference["path_tracing"]["paths_per_point"] == 4096);
  CHECK(!reference.contains("settings"));
  CHECK(!reference.contains("smooth_radiosity"));
  // Its standard error, at 4096 paths a point, is about half a percent here.
  const double noise = reference["self_error"]["max_rel_rms"].get<double>();
  CHECK(noise > 0);
  CHECK(noise < 0.01);
  CHECK(receiverRmsAgainstExact(traced) < 0.01 * 0.2);
  // The solved reference's smooth reconstruction is within 1 % of the exact point values here;
  // its leaves are constant over elements the radiosity varies across, a few percent off.
  const json& check = reference["cross_check"];
  CHECK(check["method"] == "hierarchical-radiosity");
  CHECK(check["smooth_difference"]["max_rel_rms"].get<double>() < 0.01 + noise);
  CHECK(check["difference"]["max_rel_rms"].get<double>() < 0.05);

  // Judged against it as against a solved one; the sweep names it by its paths.
  const fs::path swept = dir / "swept.json";
  requireSuccess("sweep '" + kSquares + "' --reference " + quoted(traced) +
                     " --modes static --eps 0.01 --min-area 0.05 --report " + quoted(swept),
                 dir);
  const json sweep = readJson(swept);
  CHECK(sweep["reference"]["method"] == "path-tracing");
  CHECK(sweep["reference"]["path_tracing"]["seed"] == 1);
  CHECK(sweep["runs"][0]["error"]["max_rel_rms"].get<double>() > 0);
  requireSuccess("compare " + quoted(swept) + " " + quoted(swept), dir);
  // A run solved apart and collected is the same run.
  const fs::path run = dir / "run.json", collected = dir / "collected.json";
  requireSuccess("solve '" + kSquares + "' --mode static --eps 0.01 --min-area 0.05 --reference " +
                     quoted(traced) + " --report " + quoted(run),
                 dir);
  requireSuccess("sweep '" + kSquares + "' --reference " + quoted(traced) + " --collect " +
                     quoted(run) + " --report " + quoted(collected),
                 dir);
  CHECK(readJson(collected)["runs"][0]["error"] == sweep["runs"][0]["error"]);
  // Judged against the solved reference, the run is not one of this sweep's.
  const fs::path other = dir / "other.json";
  requireSuccess("solve '" + kSquares + "' --mode static --eps 0.01 --min-area 0.05 --reference " +
                     quoted(solved) + " --report " + quoted(other),
                 dir);
  requireBadInput(
      "sweep '" + kSquares + "' --reference " + quoted(traced) + " --collect " + quoted(other),
      other.string() + ":/accuracy/reference", dir);
}

TEST_CASE("strad reference refuses each method's options under the other", "[reference]") {
  TempDir dir;
  const std::string reference = "reference '" + kSquares + "' --report " + quoted(dir / "r.json");
  requireBadInput(reference + " --method path-tracing --eps 0.01", "--method", dir);
  requireBadInput(reference + " --method path-tracing --coarser-factor 3", "--coarser-factor", dir);
  requireBadInput(reference + " --paths 100", "--paths", dir);
  requireBadInput(reference + " --method monte-carlo", "--method", dir);
  requireBadInput(reference + " --method path-tracing --paths 0", "--paths", dir);
  const fs::path other = dir / "other.json";
  requireSuccess("reference '" + kSquares + "' --eps 0.01 --min-area 0.05 --grid-spacing 0.5 " +
                     "--report " + quoted(other),
                 dir);
  requireBadInput(reference + " --method path-tracing --paths 16 --cross-check " + quoted(other),
                  "--cross-check", dir);
}

// The readers of references, solve, lifetimes and sweep reports, and compare's verdicts, on
// input made to break them (SPEC sections 3 to 5): bad input is exit 2 naming the file and the
// field (or the flag), never exit 1, and a verdict is never a pass where nothing was compared.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "solver/analysis/evaluation_grid.h"
#include "solver/scene/scene_loader.h"
#include "tests/cli_checks.h"
#include "tests/sample_report.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace strad;
using namespace strad::test;

namespace {

const std::string kBlocker = test::sceneFile("analytic/blocker-passing.json");
// Coarse settings: each solve of blocker-passing's 4 frames takes milliseconds.
const std::string kCoarse = " --eps 0.01 --min-area 0.02 --threads 1";

// A reference of blocker-passing at every frame, at coarse settings and `flags`.
fs::path makeReference(const TempDir& dir, const std::string& name, const std::string& flags = "") {
  const fs::path path = dir / name;
  requireSuccess(
      "reference '" + kBlocker + "' --stride 1" + kCoarse + flags + " --report " + quoted(path),
      dir);
  return path;
}

// `path` with its JSON changed by `edit`, written to `dir / name`.
fs::path edited(const fs::path& path, const TempDir& dir, const std::string& name, auto edit) {
  json j = readJson(path);
  edit(j);
  const fs::path out = dir / name;
  test::writeFile(out, j.dump());
  return out;
}

std::string sweepAgainst(const fs::path& reference) {
  return "sweep '" + kBlocker + "' --reference " + quoted(reference);
}

}  // namespace

TEST_CASE("against a black reference flicker is finite: 1 where the solution changes",
          "[reference][hostile]") {
  TempDir dir;
  const fs::path black =
      edited(makeReference(dir, "reference.json"), dir, "black.json", [](json& j) {
        for (json& frame : j["radiosity"])
          for (json& x : frame) x = 0.0;
      });
  const fs::path sweep = dir / "sweep.json";
  requireSuccess(sweepAgainst(black) + " --modes static" + kCoarse + " --report " + quoted(sweep),
                 dir);
  const json run = readJson(sweep)["runs"][0];
  CHECK(run["error"]["max_rel_rms"] == 1.0);
  // The blocker moves in from frame 0 to 1 and out from 2 to 3, and stands still between:
  // f = 1, 0, 1.
  CHECK(run["flicker"].get<double>() == Approx(std::sqrt(2.0 / 3)));
  const fs::path solve = dir / "solve.json";
  requireSuccess("solve '" + kBlocker + "' --mode spacetime --reference " + quoted(black) +
                     kCoarse + " --report " + quoted(solve),
                 dir);
  const double flicker = readJson(solve)["accuracy"]["flicker"];
  CHECK(flicker > 0);
  CHECK(flicker <= 1);
}

// Flicker's f_j^2 (docs/spec-extensions.md section 5) of grid values `b` against a reference
// that stands still at `r`, summed over the consecutive frames of `b`: sum w |b_j+1 - b_j|^2 /
// sum w |r|^2 over the non-emitting points.
double stillReferenceFlicker(const EvaluationGrid& grid, const json& b, const json& r) {
  // The values are single-precision radiosity, written as the shortest decimals of the floats.
  const auto at = [](const json& values, size_t c) { return double(values[c].get<float>()); };
  double sumOfSquares = 0;
  for (size_t j = 0; j + 1 < b.size(); ++j) {
    double change = 0, norm = 0;
    for (size_t i = 0; i < grid.points().size(); ++i) {
      if (grid.points()[i].emits) continue;
      for (size_t c = 3 * i; c < 3 * i + 3; ++c) {
        const double d = at(b[j + 1], c) - at(b[j], c);
        change += grid.points()[i].weight * d * d;
        norm += grid.points()[i].weight * at(r, c) * at(r, c);
      }
    }
    sumOfSquares += change / norm;
  }
  return std::sqrt(sumOfSquares / double(b.size() - 1));
}

TEST_CASE("where the reference stands still flicker is the solution's change relative to it",
          "[reference][hostile]") {
  TempDir dir;
  const fs::path moving = makeReference(dir, "reference.json");
  // Every frame holds frame 0's values: the reference's change is 0 at every pair.
  const fs::path still = edited(moving, dir, "still.json", [](json& j) {
    for (json& frame : j["radiosity"]) frame = j["radiosity"][0];
  });
  const fs::path sweep = dir / "sweep.json";
  requireSuccess(sweepAgainst(still) + " --modes static" + kCoarse + " --report " + quoted(sweep),
                 dir);
  // At the reference's own settings the solution is the moving reference to the bit.
  const json original = readJson(moving);
  const EvaluationGrid grid =
      EvaluationGrid::withSpacing(loadScene(kBlocker), original["grid"]["spacing_m"]);
  const double expected =
      stillReferenceFlicker(grid, original["radiosity"], original["radiosity"][0]);
  REQUIRE(expected > 0);  // the blocker's shadow comes and goes
  CHECK(readJson(sweep)["runs"][0]["flicker"].get<double>() == Approx(expected).epsilon(1e-12));
  // Against the unedited reference the same solution's changes are the reference's own.
  requireSuccess(sweepAgainst(moving) + " --modes static" + kCoarse + " --report " + quoted(sweep),
                 dir);
  CHECK(readJson(sweep)["runs"][0]["flicker"] == 0.0);
}

TEST_CASE("an unconverged reference is used with a warning, and the reports say so",
          "[reference][hostile]") {
  TempDir dir;
  const fs::path reference = dir / "reference.json";
  const Run made = requireSuccess("reference '" + kBlocker + "' --stride 1" + kCoarse +
                                      " --max-iterations 1 --report " + quoted(reference),
                                  dir);
  REQUIRE(readJson(reference)["converged"] == false);
  // Its solves all stopped before refining, so they agree: a self-error of 0 that bounds nothing.
  CHECK(readJson(reference)["self_error"]["max_rel_rms"] == 0.0);
  CHECK(made.err.find("warning: a frame of the reference or of its self-error's solves stopped "
                      "before converging") != std::string::npos);
  CHECK(made.err.find("its self-error (0 %) does not bound its own error") != std::string::npos);
  const fs::path sweep = dir / "sweep.json";
  const Run swept = requireSuccess(
      sweepAgainst(reference) + " --modes static" + kCoarse + " --report " + quoted(sweep), dir);
  CHECK(swept.err.find("warning: " + reference.string() + ": the reference did not converge") !=
        std::string::npos);
  CHECK(swept.err.find("its self-error does not bound its own error") != std::string::npos);
  CHECK(readJson(sweep)["reference"]["converged"] == false);
  const fs::path solve = dir / "solve.json";
  const Run solved = requireSuccess("solve '" + kBlocker + "' --mode static --reference " +
                                        quoted(reference) + kCoarse + " --report " + quoted(solve),
                                    dir);
  CHECK(solved.err.find("the reference did not converge") != std::string::npos);
  CHECK(readJson(solve)["accuracy"]["reference"]["converged"] == false);
  // A converged one says so too, without the warning.
  // Stalled at single precision short of a tolerance finer than a float can certify: not
  // converged either, and said so for that reason.
  const fs::path stalled = dir / "stalled.json";
  const Run stalledRun = requireSuccess("reference '" + kBlocker + "' --stride 1" + kCoarse +
                                            " --tolerance 1e-12 --report " + quoted(stalled),
                                        dir);
  CHECK(readJson(stalled)["converged"] == false);
  CHECK(stalledRun.err.find("where single precision stalls short of --tolerance") !=
        std::string::npos);
  const fs::path converged = makeReference(dir, "converged.json");
  const Run quiet = requireSuccess(
      sweepAgainst(converged) + " --modes static" + kCoarse + " --report " + quoted(sweep), dir);
  CHECK(quiet.err.find("did not converge") == std::string::npos);
  CHECK(readJson(sweep)["reference"]["converged"] == true);
  // Every reference strad wrote says whether it converged: one that does not is refused.
  const fs::path unsaid =
      edited(converged, dir, "unsaid.json", [](json& j) { j.erase("converged"); });
  requireBadInput(sweepAgainst(unsaid) + " --modes static" + kCoarse,
                  unsaid.string() + ":/converged: missing required key", dir);
  requireBadInput("solve '" + kBlocker + "' --mode static --reference " + quoted(unsaid) + kCoarse,
                  unsaid.string() + ":/converged: missing required key", dir);
}

TEST_CASE("compare refuses what it cannot compare, naming both kinds, the field or the flag",
          "[cli][hostile]") {
  TempDir dir;
  const fs::path solve = dir / "solve.json", lifetimes = dir / "lifetimes.json",
                 sweep = dir / "sweep.json";
  requireSuccess("solve '" + kBlocker + "' --mode static" + kCoarse + " --report " + quoted(solve),
                 dir);
  requireSuccess("lifetimes '" + kBlocker + "'" + kCoarse + " --report " + quoted(lifetimes), dir);
  const fs::path reference = makeReference(dir, "reference.json");
  requireSuccess(sweepAgainst(reference) +
                     " --eps 0.02,0.01 --min-area 0.02 --threads 1 --report " + quoted(sweep),
                 dir);
  const auto compare = [](const fs::path& base, const fs::path& current) {
    return "compare " + quoted(base) + " " + quoted(current);
  };

  SECTION("a sweep without runs, or without one of BASE's") {
    const fs::path empty =
        edited(sweep, dir, "empty.json", [](json& j) { j["runs"] = json::array(); });
    requireBadInput(compare(sweep, empty), empty.string() + ":/runs: no run", dir);
    requireBadInput(compare(empty, sweep), empty.string() + ":/runs: no run", dir);
    const fs::path other = edited(sweep, dir, "other.json", [](json& j) {
      for (json& run : j["runs"]) run["settings"]["eps"] = 0.5;
    });
    requireBadInput(compare(sweep, other), other.string() + ":/runs: has none of BASE's runs", dir);
  }
  SECTION("reports of different kinds") {
    const Run run = requireBadInput(compare(solve, lifetimes), lifetimes.string() + ":/mode", dir);
    CHECK(run.err.find("is a lifetimes report but BASE is a solve report") != std::string::npos);
    requireBadInput(compare(lifetimes, solve), solve.string() + ":/mode: is a solve report", dir);
    requireBadInput(compare(sweep, solve), solve.string() + ":/format: is a solve report", dir);
    requireBadInput(compare(solve, sweep), sweep.string() + ":/format: is a sweep report", dir);
  }
  SECTION("lifetimes reports: table1 compared, at one energy threshold") {
    const Run same = requireSuccess(compare(lifetimes, lifetimes), dir);
    CHECK(same.out.find("table1.direct_constant_fraction at 0.01") != std::string::npos);
    CHECK(same.out.find("table1.indirect_constant_fraction at 0.01") != std::string::npos);
    const fs::path base = edited(lifetimes, dir, "base.json", [](json& j) {
      j["table1"]["direct_constant_fraction"] = 0.6;
      j["sensitivity"][0]["table1"]["direct_constant_fraction"] = 0.6;
    });
    const fs::path dropped = edited(lifetimes, dir, "dropped.json", [](json& j) {
      j["table1"]["direct_constant_fraction"] = 0.4;
      j["sensitivity"][0]["table1"]["direct_constant_fraction"] = 0.4;
    });
    const Run regressed = runStrad(compare(base, dropped), dir);
    CHECK(regressed.exitCode == 1);
    CHECK(regressed.out.find("REGRESSION") != std::string::npos);
    CHECK(runStrad(compare(base, dropped) + " --max-table1-drop 0.25", dir).exitCode == 0);
    const fs::path threshold = edited(lifetimes, dir, "threshold.json", [](json& j) {
      j["energy_threshold"] = 0.05;
      j["sensitivity"][0]["energy_threshold"] = 0.05;
    });
    requireBadInput(compare(lifetimes, threshold), threshold.string() + ":/energy_threshold", dir);
    const fs::path beyond = edited(lifetimes, dir, "beyond.json", [](json& j) {
      j["table1"]["indirect_constant_fraction"] = 1.5;
    });
    requireBadInput(compare(lifetimes, beyond),
                    beyond.string() + ":/table1/indirect_constant_fraction", dir);
  }
  SECTION("limits that do not apply to the reports' kind") {
    for (const auto& [flag, report] :
         std::vector<std::pair<std::string, fs::path>>{{"--max-speedup-drop", solve},
                                                       {"--max-run-error-growth", lifetimes},
                                                       {"--max-error-growth", solve},
                                                       {"--max-table1-drop", solve},
                                                       {"--max-slowdown", sweep},
                                                       {"--max-memory-growth", sweep},
                                                       {"--max-radiosity-change", sweep}}) {
      const Run run = requireBadInput(compare(report, report) + " " + flag + " 2", flag, dir);
      CHECK(run.err.find("does not apply to") != std::string::npos);
    }
    requireSuccess(compare(solve, solve) + " --max-slowdown 2 --max-radiosity-change 0.1", dir);
    requireSuccess(compare(sweep, sweep) + " --max-speedup-drop 2", dir);
  }
  SECTION("sweeps whose reference did not converge, or does not say, compare with a note") {
    const fs::path unconverged = edited(sweep, dir, "unconverged.json",
                                        [](json& j) { j["reference"]["converged"] = false; });
    const fs::path unsaid =
        edited(sweep, dir, "unsaid.json", [](json& j) { j["reference"].erase("converged"); });
    const Run run = requireSuccess(compare(unsaid, unconverged), dir);
    CHECK(run.out.find("note: NEW's reference did not converge: ") != std::string::npos);
    CHECK(run.out.find("note: BASE's sweep does not say whether its reference converged") !=
          std::string::npos);
    const Run converged = requireSuccess(compare(sweep, sweep), dir);
    CHECK(converged.out.find("converge") == std::string::npos);
  }
  SECTION("a run's provenance of the wrong type") {
    const fs::path commit =
        edited(solve, dir, "commit.json", [](json& j) { j["run"]["git_commit"] = 5; });
    requireBadInput(compare(solve, commit), commit.string() + ":/run/git_commit", dir);
    const fs::path machine =
        edited(solve, dir, "machine.json", [](json& j) { j["run"]["machine"] = "host"; });
    requireBadInput(compare(machine, solve), machine.string() + ":/run/machine", dir);
    const fs::path cores =
        edited(solve, dir, "cores.json", [](json& j) { j["run"]["machine"]["cores"] = "x"; });
    requireBadInput(compare(solve, cores), cores.string() + ":/run/machine/cores", dir);
    const fs::path version =
        edited(solve, dir, "version.json", [](json& j) { j["run"]["strad_version"] = 1; });
    requireBadInput(compare(version, solve), version.string() + ":/run/strad_version", dir);
  }
}

TEST_CASE("reference refuses coarser settings beyond a double before solving",
          "[reference][hostile]") {
  TempDir dir;
  const std::string reference =
      "reference '" + kBlocker + "' --stride 3 --report " + quoted(dir / "reference.json");
  requireBadInput(reference + kCoarse + " --coarser-factor 1e300", "--coarser-factor", dir);
  requireBadInput(reference + " --eps 1e308 --min-area 0.02", "--eps", dir);
  requireBadInput(reference + " --eps 0.01 --min-area 1e308", "--min-area", dir);
  requireBadInput(reference + " --eps 0.01 --min-area-fraction 0.5", "--min-area-fraction", dir);
  CHECK_FALSE(fs::exists(dir / "reference.json"));
  // --min-area-fraction replaces the reference's default smallest area.
  requireSuccess(reference + " --eps 0.01 --min-area-fraction 0.01", dir);
  const json settings = readJson(dir / "reference.json")["settings"];
  CHECK(settings["min_area_fraction"] == 0.01);
  CHECK(settings["min_area"].get<double>() > 0.0005);
}

TEST_CASE("a reference's values and fields no solve writes are exit 2 naming the field",
          "[reference][hostile]") {
  TempDir dir;
  const fs::path reference = makeReference(dir, "reference.json");
  const std::string sweep = " --modes static" + kCoarse;
  for (const auto& [pointer, value] :
       std::vector<std::pair<std::string, json>>{{"/radiosity/1/7", 1e300},
                                                 {"/radiosity/0/2", 1e308},
                                                 {"/radiosity/0/2", 3.5e38},  // beyond a float
                                                 {"/smooth_radiosity/2/4", 1e300},
                                                 {"/radiosity/3/5", -0.25},
                                                 {"/settings/oracle", "oracle-of-delphi"},
                                                 {"/self_error/coarser_settings/oracle", "nope"},
                                                 {"/self_error/error/per_frame", json::array()},
                                                 {"/self_error/coarsest_error/per_frame", {0.1}},
                                                 {"/timing/total_s", -1}}) {
    const fs::path bad = edited(reference, dir, "bad.json",
                                [&](json& j) { j[json::json_pointer(pointer)] = value; });
    INFO(pointer << " = " << value.dump());
    requireBadInput(sweepAgainst(bad) + sweep, bad.string() + ":" + pointer, dir);
    requireBadInput(
        "solve '" + kBlocker + "' --mode static" + kCoarse + " --reference " + quoted(bad),
        bad.string() + ":" + pointer, dir);
  }
}

TEST_CASE("sweep --collect refuses runs judged on another grid, and collects each run once",
          "[reference][hostile]") {
  TempDir dir;
  const fs::path reference = makeReference(dir, "reference.json");
  const fs::path wider = makeReference(dir, "wider.json", " --grid-spacing 0.5");
  const fs::path run = dir / "run.json", other = dir / "other.json";
  for (const fs::path& judgedBy : {reference, wider})
    requireSuccess("solve '" + kBlocker +
                       "' --mode static --eps 0.02 --min-area 0.02 --threads 1 "
                       "--reference " +
                       quoted(judgedBy) + " --report " +
                       quoted(judgedBy == reference ? run : other),
                   dir);
  const std::string collect = sweepAgainst(reference) + " --collect ";
  requireBadInput(collect + quoted(other), other.string() + ":/accuracy/reference/grid_spacing_m",
                  dir);
  requireSuccess(collect + quoted(run), dir);
  requireBadInput(collect + test::quoted(run.string() + "," + run.string()),
                  "--collect: " + run.string() + " is given twice", dir);
  // Another file of the same run.
  fs::copy_file(run, dir / "copy.json");
  requireBadInput(collect + test::quoted(run.string() + "," + (dir / "copy.json").string()),
                  (dir / "copy.json").string() + ":/settings", dir);
}

TEST_CASE("sweep refuses a list item given twice and --collect with solving flags",
          "[reference][hostile]") {
  TempDir dir;
  const fs::path reference = makeReference(dir, "reference.json");
  const std::string sweep = sweepAgainst(reference);
  for (const auto& [flag, list, item] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"--eps", "0.001,0.001", "0.001"},
           {"--eps", "0.01,0.02,1e-2", "0.01"},
           {"--min-area", "0.02,0.04,0.02", "0.02"},
           {"--modes", "static,static", "static"},
           {"--oracle", "bf,volumes,bf", "bf"},
           {"--error-levels", "0.05,0.05", "0.05"}})
    requireBadInput(sweep + " " + flag + " " + list, flag + ": " + item + " is given twice", dir);
  const fs::path run = dir / "run.json";
  requireSuccess("solve '" + kBlocker + "' --mode static" + kCoarse + " --reference " +
                     quoted(reference) + " --report " + quoted(run),
                 dir);
  for (const std::string flag :
       {"--threads 1", "--max-iterations 5", "--tolerance 0.01", "--rays 4", "--quadrature-order 2",
        "--max-memory 1G", "--modes static", "--eps 0.01", "--min-area 0.02", "--oracle bf"})
    requireBadInput(sweep + " --collect " + quoted(run) + " " + flag,
                    flag.substr(0, flag.find(' ')) + ": not with --collect", dir);
  requireSuccess(sweep + " --collect " + quoted(run) + " --error-levels 0.1 --report " +
                     quoted(dir / "sweep.json"),
                 dir);
}

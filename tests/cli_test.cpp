// The `strad` program from the outside (SPEC sections 2 to 4): exit codes, one-line errors,
// reports written whole or not at all, and `strad compare`'s verdicts.

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/sample_report.h"
#include "tests/support.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using strad::test::readFile;
using strad::test::Run;
using strad::test::runStrad;
using strad::test::TempDir;
using strad::test::writeFile;

void requireOneErrorLine(const Run& run, int exitCode) {
  INFO("stderr: " << run.err);
  REQUIRE(run.exitCode == exitCode);
  REQUIRE(run.errLines() == 1);
  REQUIRE(run.err.rfind("error: ", 0) == 0);
}

const std::string kParallelSquares = strad::test::sceneFile("analytic/parallel-squares.json");

// A complete solve report from the real writer, with numbers chosen by hand.
json syntheticSolveReport() {
  return strad::makeSolveReport(strad::test::sampleSolution(), strad::test::sampleScene(),
                                strad::test::sampleContext());
}

json syntheticBenchReport(double maxRelRms) {
  strad::Solution spacetime = strad::test::sampleSolution();
  spacetime.mode = strad::Mode::SpaceTime;
  const strad::RadiosityDifference error =
      strad::RadiosityDifference::of({maxRelRms / 2, maxRelRms});
  return strad::makeBenchReport(strad::test::sampleSolution(), spacetime, error, error,
                                strad::test::sampleScene(), strad::test::sampleContext());
}

void writeJson(const fs::path& path, const json& value) {
  writeFile(path, value.dump(2));
}

}  // namespace

TEST_CASE("strad --help and every subcommand's --help exit 0 and describe the flags", "[cli]") {
  TempDir dir;
  const Run top = runStrad("--help", dir);
  REQUIRE(top.exitCode == 0);
  for (const char* command : {"solve", "bench", "lifetimes", "compare"})
    CHECK(top.out.find(command) != std::string::npos);
  for (const char* command : {"solve", "bench", "lifetimes"}) {
    const Run run = runStrad(std::string(command) + " --help", dir);
    REQUIRE(run.exitCode == 0);
    for (const char* flag : {"--report", "--eps", "--min-area", "--oracle", "--threads",
                             "--tolerance", "--max-iterations", "--rays"})
      CHECK(run.out.find(flag) != std::string::npos);
  }
  const Run solve = runStrad("solve --help", dir);
  CHECK(solve.out.find("--mode") != std::string::npos);
  const Run compare = runStrad("compare --help", dir);
  REQUIRE(compare.exitCode == 0);
  for (const char* flag : {"--max-slowdown", "--max-memory-growth", "--max-error-growth"})
    CHECK(compare.out.find(flag) != std::string::npos);
}

TEST_CASE("bad usage exits 2 with one error line naming the flag", "[cli]") {
  TempDir dir;
  const std::string scene = "'" + kParallelSquares + "'";
  const std::pair<std::string, std::string> cases[] = {
      {"", "strad"},
      {"frobnicate", "frobnicate"},
      {"solve " + scene + " --mode static --bogus 1", "--bogus"},
      {"solve " + scene + " --mode static --eps", "--eps"},
      {"solve " + scene + " --mode static --eps nan", "--eps"},
      {"solve " + scene + " --mode static --eps inf", "--eps"},
      {"solve " + scene + " --mode static --eps -0.1", "--eps"},
      {"solve " + scene + " --mode static --eps=abc", "--eps"},
      {"solve " + scene + " --mode static --min-area 0", "--min-area"},
      {"solve " + scene + " --mode static --min-area=-1", "--min-area"},
      {"solve " + scene + " --mode static --threads -1", "--threads"},
      {"solve " + scene + " --mode static --threads 1.5", "--threads"},
      {"solve " + scene + " --mode static --oracle nonsense", "--oracle"},
      {"solve " + scene + " --mode sideways", "--mode"},
      {"solve " + scene + " --mode spacetime --time-basis quadratic", "--time-basis"},
      {"solve " + scene, "--mode"},
      {"solve --mode static", "SCENE"},
      {"solve " + scene + " " + scene + " --mode static", scene.substr(1, scene.size() - 2)},
      {"solve " + scene + " --mode static --eps 0.1 --eps 0.2", "--eps"},
      {"bench " + scene + " --rays 0", "--rays"},
      {"lifetimes " + scene + " --max-iterations x", "--max-iterations"},
      {"compare a.json", "NEW"},
      {"compare a.json b.json --max-slowdown 0", "--max-slowdown"},
  };
  for (const auto& [arguments, where] : cases) {
    INFO("strad " << arguments);
    const Run run = runStrad(arguments, dir);
    requireOneErrorLine(run, 2);
    CHECK(run.err.rfind("error: " + where + ": ", 0) == 0);
    CHECK(run.out.empty());
  }
  // A choice's error lists the known values.
  const Run basis = runStrad("solve " + scene + " --mode spacetime --time-basis quadratic", dir);
  CHECK(basis.err.find("known: constant, linear") != std::string::npos);
}

TEST_CASE("out-of-range flags say the range, and tiny and huge numbers are called what they are",
          "[cli]") {
  TempDir dir;
  const std::string solve = "solve '" + kParallelSquares + "' --mode static ";
  const std::pair<std::string, std::string> cases[] = {
      {"--rays 2000000000", "error: --rays: must lie in [1, 256], got 2000000000"},
      {"--rays 99999999999999999999",
       "error: --rays: must lie in [1, 256], got 99999999999999999999"},
      {"--rays 300", "error: --rays: must lie in [1, 256], got 300"},
      {"--quadrature-order 17", "error: --quadrature-order: must lie in [1, 16], got 17"},
      {"--quadrature-order 0", "error: --quadrature-order: must lie in [1, 16], got 0"},
      {"--threads 3000000000", "error: --threads: must lie in [0, 1024], got 3000000000"},
      {"--min-area 1e-400",
       "error: --min-area: \"1e-400\" is too small for a double: it rounds to 0"},
      {"--eps 1e999",
       "error: --eps: \"1e999\" is not a finite number (beyond the range of a double, 1.8e308)"},
      {"--eps inf", "error: --eps: \"inf\" is not a finite number"},
      {"--eps nan", "error: --eps: \"nan\" is not a number"},
      {"--max-iterations 2.5", "error: --max-iterations: \"2.5\" is not an integer"},
  };
  for (const auto& [flags, message] : cases) {
    INFO("strad " << solve << flags);
    const Run run = runStrad(solve + flags, dir);
    requireOneErrorLine(run, 2);
    CHECK(run.err == message + "\n");
  }
  // 1e-320 is subnormal but a number above 0: accepted, and the scene solves as with any tiny
  // --min-area it cannot reach.
  const Run tiny = runStrad(solve + "--min-area 1e-320 --eps 0.5", dir);
  INFO(tiny.err);
  CHECK(tiny.exitCode == 0);
  // The largest accepted values are used as given, and the report says so.
  const Run largest = runStrad(solve + "--rays 256 --quadrature-order 16", dir);
  REQUIRE(largest.exitCode == 0);
  const json settings = json::parse(largest.out)["settings"];
  CHECK(settings["rays_per_link"] == 256);
  CHECK(settings["quadrature_order"] == 16);
}

TEST_CASE("solve - says that a scene is not read from stdin", "[cli]") {
  TempDir dir;
  const Run run = runStrad("solve - --mode static", dir);
  requireOneErrorLine(run, 2);
  CHECK(run.err.rfind("error: -: a scene is read from its file, not from stdin", 0) == 0);
}

TEST_CASE("a missing or bad scene exits 2 naming the file and JSON pointer, writing nothing",
          "[cli]") {
  TempDir dir;
  const fs::path report = dir / "report.json";
  const Run missing = runStrad("solve '" + (dir / "no-such.json").string() +
                                   "' --mode static --report '" + report.string() + "'",
                               dir);
  requireOneErrorLine(missing, 2);
  CHECK(missing.err.find("no-such.json") != std::string::npos);

  json scene = json::parse(readFile(kParallelSquares));
  scene["objects"][1]["material"] = "undefined-material";
  const fs::path badScene = dir / "bad.json";
  writeJson(badScene, scene);
  const Run bad = runStrad(
      "solve '" + badScene.string() + "' --mode static --report '" + report.string() + "'", dir);
  requireOneErrorLine(bad, 2);
  CHECK(bad.err.find(badScene.string() + ":/objects/1") != std::string::npos);
  CHECK_FALSE(fs::exists(report));
  CHECK(bad.out.empty());
}

TEST_CASE("a report or image onto one of the run's inputs is refused, the input untouched",
          "[cli]") {
  TempDir dir;
  json scene = json::parse(readFile(kParallelSquares));
  scene["objects"].push_back({{"name", "mesh"},
                              {"material", scene["objects"][1]["material"]},
                              {"shape", {{"type", "obj"}, {"path", "mesh.obj"}}}});
  const fs::path scenePath = dir / "scene.json", obj = dir / "mesh.obj";
  writeJson(scenePath, scene);
  writeFile(obj, "v 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\n");
  fs::create_symlink("scene.json", dir / "link.json");
  const std::string sceneText = readFile(scenePath), objText = readFile(obj);
  const std::string solve = "solve '" + scenePath.string() + "' --mode static --report ";
  for (const fs::path& output : {scenePath, obj, dir / "link.json"}) {
    INFO(output);
    const Run run = runStrad(solve + "'" + output.string() + "'", dir);
    requireOneErrorLine(run, 2);
    CHECK(run.err.rfind("error: " + output.string() + ": is an input of this run", 0) == 0);
  }
  const Run render = runStrad(
      "render '" + scenePath.string() + "' --mode static --frame 0 --out '" + obj.string() + "'",
      dir);
  requireOneErrorLine(render, 2);
  CHECK(readFile(scenePath) == sceneText);
  CHECK(readFile(obj) == objText);
  CHECK(fs::is_symlink(dir / "link.json"));
}

TEST_CASE("a report into a directory that does not exist is refused before solving", "[cli]") {
  TempDir dir;
  const fs::path report = dir / "missing-dir" / "report.json";
  const Run run = runStrad(
      "solve '" + kParallelSquares + "' --mode static --report '" + report.string() + "'", dir);
  requireOneErrorLine(run, 2);
  CHECK(run.err.find("report.json") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "missing-dir"));
}

TEST_CASE("strad solve --repeat N: the same numbers, timed as the median of N runs", "[cli]") {
  TempDir dir;
  const std::string solve = "solve '" + strad::test::sceneFile("analytic/blocker-crossing.json") +
                            "' --mode spacetime --threads 1 --eps 0.01 ";
  const fs::path once = dir / "once.json", thrice = dir / "thrice.json";
  REQUIRE(runStrad(solve + "--report '" + once.string() + "'", dir).exitCode == 0);
  REQUIRE(runStrad(solve + "--repeat 3 --report '" + thrice.string() + "'", dir).exitCode == 0);
  const json a = strad::JsonDocument(once, strad::kReportFormat).json();
  const json b = strad::JsonDocument(thrice, strad::kReportFormat).json();
  CHECK_FALSE(a["timing"].contains("repeat_total_s"));
  std::vector<double> totals = b["timing"]["repeat_total_s"].get<std::vector<double>>();
  REQUIRE(totals.size() == 3);
  std::sort(totals.begin(), totals.end());
  CHECK(b["timing"]["total_s"].get<double>() == totals[1]);
  CHECK(a["objects"] == b["objects"]);
  CHECK(a["counts"] == b["counts"]);
  // compare reads it back; a count outside 1 to 100 is refused.
  CHECK(runStrad("compare '" + once.string() + "' '" + thrice.string() + "' --machine-independent",
                 dir)
            .exitCode == 0);
  for (const char* bad : {"0", "101", "x"})
    requireOneErrorLine(runStrad(solve + "--repeat " + bad, dir), 2);
}

TEST_CASE("strad solve --mode static writes a complete report that compares equal to itself",
          "[cli]") {
  REQUIRE(fs::exists(kParallelSquares));
  TempDir dir;
  const fs::path reportPath = dir / "report.json";
  const Run run = runStrad("solve '" + kParallelSquares + "' --mode static --threads 1 --report='" +
                               reportPath.string() + "'",
                           dir);
  INFO("stderr: " << run.err);
  REQUIRE(run.exitCode == 0);
  CHECK(run.err.empty());  // no progress bar when stderr is not a terminal
  for (const auto& entry : fs::directory_iterator(dir.path()))
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);

  const json report = strad::JsonDocument(reportPath, strad::kReportFormat).json();
  CHECK(report["mode"] == "static");
  CHECK(report["scene"] == "parallel-squares");
  CHECK(report["frames"] == 1);
  CHECK(report["settings"]["threads"] == 1);
  CHECK(report["settings"]["oracle"] == "bf");
  CHECK(report["timing"]["total_s"].get<double>() > 0);
  CHECK(report["memory"]["peak_rss_bytes"].get<double>() > 1e6);
  CHECK(report["counts"]["elements"].get<double>() >= 2);
  CHECK(report["scene_hash"].is_string());
  CHECK(report["run"]["git_commit"].is_string());
  // The scene's exact answer: receiver mean radiosity 0.5 * 2 * F with F = 0.199825.
  REQUIRE(report["objects"].size() == 2);
  CHECK(report["objects"][0]["radiosity"][0][0].get<double>() == Approx(2.0));
  CHECK(report["objects"][1]["radiosity"][0][1].get<double>() == Approx(0.199825).epsilon(0.02));
  CHECK(report["objects"][1]["area"].get<double>() == Approx(1.0));

  const Run self =
      runStrad("compare '" + reportPath.string() + "' '" + reportPath.string() + "'", dir);
  INFO("compare stdout: " << self.out);
  CHECK(self.exitCode == 0);
  CHECK(self.out.find("timing.total_s") != std::string::npos);

  // --report - (the default) puts the same kind of report on stdout.
  const Run toStdout = runStrad("solve '" + kParallelSquares + "' --mode static", dir);
  REQUIRE(toStdout.exitCode == 0);
  CHECK(json::parse(toStdout.out)["format"] == "strad-report/1");
}

TEST_CASE("strad bench runs each mode at its own default eps and time basis unless given",
          "[cli]") {
  TempDir dir;
  const fs::path reportPath = dir / "bench.json";
  const auto bench = [&](const std::string& scene, const std::string& flags) {
    const Run run = runStrad("bench '" + scene + "' --threads 1 --min-area 0.01 " + flags +
                                 " --report '" + reportPath.string() + "'",
                             dir);
    INFO("stderr: " << run.err);
    REQUIRE(run.exitCode == 0);
    return strad::JsonDocument(reportPath, strad::kReportFormat).json();
  };
  const std::string moving = strad::test::sceneFile("analytic/blocker-passing.json");
  const json defaults = bench(moving, "");
  CHECK(defaults["static"]["settings"]["eps"] == strad::kFrameByFrameEps);
  CHECK(defaults["spacetime"]["settings"]["eps"] == strad::kSpaceTimeEps);
  CHECK(defaults["comparison"]["same_settings"] == false);
  // Space-time's default basis is linear where something moves; a frame's elements hold one
  // frame, which a slope cannot tell from a constant.
  CHECK(defaults["static"]["settings"]["time_basis"] == "constant");
  CHECK(defaults["spacetime"]["settings"]["time_basis"] == "linear");
  const json constant = bench(moving, "--time-basis constant");
  CHECK(constant["spacetime"]["settings"]["time_basis"] == "constant");
  // The default is the linear basis in full, the oracle's line fits with it: the same solve as
  // when it is given.
  const json linear = bench(moving, "--time-basis linear");
  CHECK(linear["spacetime"]["counts"] == defaults["spacetime"]["counts"]);
  CHECK(linear["spacetime"]["objects"] == defaults["spacetime"]["objects"]);
  CHECK(constant["spacetime"]["counts"] != defaults["spacetime"]["counts"]);
  const json given = bench(moving, "--eps 0.01");
  CHECK(given["static"]["settings"]["eps"] == 0.01);
  CHECK(given["spacetime"]["settings"]["eps"] == 0.01);
  CHECK(given["comparison"]["same_settings"] == true);
  // Where nothing moves, space-time's hierarchy is a frame's: it takes frame by frame's eps.
  const json still = bench(kParallelSquares, "");
  CHECK(still["spacetime"]["settings"]["eps"] == strad::kFrameByFrameEps);
  CHECK(still["spacetime"]["settings"]["time_basis"] == "constant");
  CHECK(still["comparison"]["same_settings"] == true);
}

TEST_CASE("a solve stopped at the iteration cap says so in its report and on stderr", "[cli]") {
  TempDir dir;
  const std::string furnace = strad::test::sceneFile("analytic/furnace-0.99.json");
  const fs::path capped = dir / "capped.json", full = dir / "full.json";
  const Run run = runStrad("solve '" + furnace + "' --mode spacetime --min-area 0.05 " +
                               "--max-iterations 3 --report '" + capped.string() + "'",
                           dir);
  REQUIRE(run.exitCode == 0);
  CHECK(run.err.find("warning: ") != std::string::npos);
  CHECK(run.err.find("converged") != std::string::npos);
  const json report = json::parse(readFile(capped));
  CHECK(report["converged"] == false);
  CHECK(report["last_change"].get<double>() > 0);
  CHECK(report["counts"]["iterations"] == 3);
  // Uncapped, the same solve converges, quietly.
  const Run quiet = runStrad(
      "solve '" + furnace + "' --mode static --min-area 0.05 --report '" + full.string() + "'",
      dir);
  REQUIRE(quiet.exitCode == 0);
  CHECK(quiet.err.empty());
  CHECK(json::parse(readFile(full))["converged"] == true);
}

TEST_CASE("progress shows frames, passes and iterations on a terminal", "[cli]") {
  // script(1) gives strad a terminal for stderr (Debian's bsdutils, which scripts/setup.sh
  // installs).
  if (std::system("command -v script >/dev/null 2>&1") != 0)
    FAIL("script(1) is missing: install bsdutils (scripts/setup.sh does)");
  TempDir dir;
  const std::string command = "script -qec \"'" + std::string(STRAD_BINARY) + "' solve '" +
                              kParallelSquares + "' --mode static --report /dev/null\" '" +
                              (dir / "typescript").string() + "' >'" +
                              (dir / "screen.txt").string() + "' 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  const std::string screen = readFile(dir / "screen.txt");
  INFO(screen);
  CHECK(screen.find("frame 1 of 1") != std::string::npos);
  CHECK(screen.find("pass ") != std::string::npos);
  CHECK(screen.find("iteration ") != std::string::npos);
}

TEST_CASE("strad compare: within limits, slower, bigger, and not comparable", "[cli]") {
  TempDir dir;
  const fs::path base = dir / "base.json", other = dir / "new.json";
  json report = syntheticSolveReport();
  writeJson(base, report);
  const std::string pair = "'" + base.string() + "' '" + other.string() + "'";

  SECTION("itself") {
    writeJson(other, report);
    const Run run = runStrad("compare " + pair, dir);
    INFO(run.out << run.err);
    CHECK(run.exitCode == 0);
    CHECK(run.out.find("result: within limits") != std::string::npos);
  }
  SECTION("slower within the default limit") {
    report["timing"]["total_s"] = 1.65;
    writeJson(other, report);
    CHECK(runStrad("compare " + pair, dir).exitCode == 0);
    CHECK(runStrad("compare " + pair + " --max-slowdown 1.05", dir).exitCode == 1);
  }
  SECTION("twice as slow") {
    report["timing"]["total_s"] = 3.0;
    writeJson(other, report);
    const Run run = runStrad("compare " + pair, dir);
    CHECK(run.exitCode == 1);
    CHECK(run.out.find("REGRESSION") != std::string::npos);
    CHECK(runStrad("compare " + pair + " --max-slowdown=2.5", dir).exitCode == 0);
  }
  SECTION("more hierarchy memory") {
    report["memory"]["hierarchy_bytes"] = 5000;
    writeJson(other, report);
    // Its kinds no longer add up to it: refused, naming them.
    const Run inconsistent = runStrad("compare " + pair, dir);
    requireOneErrorLine(inconsistent, 2);
    CHECK(inconsistent.err.find("/memory/hierarchy_bytes_by_kind: adds up to 4096") !=
          std::string::npos);
    report["memory"]["hierarchy_bytes_by_kind"]["links"] = 5000 - 3072;
    writeJson(other, report);
    CHECK(runStrad("compare " + pair, dir).exitCode == 1);
    CHECK(runStrad("compare " + pair + " --max-memory-growth 1.3", dir).exitCode == 0);
  }
  SECTION("more work: shadow rays, form factors or links beyond 1.1x, named") {
    for (const char* count : {"rays", "form_factors", "links"}) report["counts"][count] = 1000;
    writeJson(base, report);
    for (const char* count : {"rays", "form_factors", "links"}) {
      INFO(count);
      json grown = report;
      grown["counts"][count] = 1050;
      writeJson(other, grown);
      CHECK(runStrad("compare " + pair, dir).exitCode == 0);
      grown["counts"][count] = 1200;
      writeJson(other, grown);
      const Run run = runStrad("compare " + pair, dir);
      CHECK(run.exitCode == 1);
      CHECK(run.out.find("counts." + std::string(count)) != std::string::npos);
      CHECK(runStrad("compare " + pair + " --max-work-growth 1.5", dir).exitCode == 0);
    }
  }
  SECTION("machine-independent: times and peak RSS shown, not checked") {
    report["timing"]["total_s"] = 30.0;
    report["memory"]["peak_rss_bytes"] = report["memory"]["peak_rss_bytes"].get<double>() * 10;
    writeJson(other, report);
    CHECK(runStrad("compare " + pair, dir).exitCode == 1);
    CHECK(runStrad("compare " + pair + " --machine-independent", dir).exitCode == 0);
    report["counts"]["links"] = report["counts"]["links"].get<double>() * 2;
    writeJson(other, report);
    CHECK(runStrad("compare " + pair + " --machine-independent", dir).exitCode == 1);
  }
  SECTION("changed radiosity is shown, and fails only when asked to") {
    report["objects"][1]["radiosity"][1] = {0.8, 0.8, 0.8};
    writeJson(other, report);
    CHECK(runStrad("compare " + pair, dir).exitCode == 0);
    CHECK(runStrad("compare " + pair + " --max-radiosity-change 0.01", dir).exitCode == 1);
  }
  SECTION("another scene") {
    report["scene_hash"] = "def456";
    writeJson(other, report);
    const Run run = runStrad("compare " + pair, dir);
    requireOneErrorLine(run, 2);
    CHECK(run.err.find("scene_hash") != std::string::npos);
  }
  SECTION("other settings") {
    report["settings"]["eps"] = 0.02;
    writeJson(other, report);
    const Run run = runStrad("compare " + pair, dir);
    requireOneErrorLine(run, 2);
    CHECK(run.err.find("/settings/eps") != std::string::npos);
  }
  SECTION("other thread counts are only a note") {
    report["settings"]["threads"] = 2;
    writeJson(other, report);
    const Run run = runStrad("compare " + pair, dir);
    CHECK(run.exitCode == 0);
    CHECK(run.out.find("threads") != std::string::npos);
  }
  SECTION("not a report") {
    writeFile(other, "{ not json");
    requireOneErrorLine(runStrad("compare " + pair, dir), 2);
    writeJson(other, json{{"format", "strad-scene/1"}});
    requireOneErrorLine(runStrad("compare " + pair, dir), 2);
    requireOneErrorLine(runStrad("compare " + pair + "x", dir), 2);
    report["mode"] = 3;  // a key of the wrong type
    writeJson(other, report);
    requireOneErrorLine(runStrad("compare " + pair, dir), 2);
  }
  SECTION("impossible values are bad input, not a regression") {
    const std::pair<json::json_pointer, json> impossible[] = {
        {"/timing/total_s"_json_pointer, -1.5},
        {"/timing/gather_s"_json_pointer, -0.1},
        {"/counts/links"_json_pointer, -420},
        {"/counts/elements"_json_pointer, 4.5},
        {"/memory/peak_rss_bytes"_json_pointer, -1},
        {"/memory/hierarchy_bytes"_json_pointer, -4096},
        {"/frames"_json_pointer, 0},
        {"/settings/min_area"_json_pointer, 0},
        {"/settings/eps"_json_pointer, -0.01},
        {"/settings/rays_per_link"_json_pointer, 300},
        {"/settings/quadrature_order"_json_pointer, 40},
        {"/objects/0/area"_json_pointer, 0},
        {"/objects/0/radiosity/1"_json_pointer, {0.1, 0.2, -0.6}},
    };
    for (const auto& [pointer, value] : impossible) {
      json bad = report;
      bad[pointer] = value;
      writeJson(other, bad);
      INFO(pointer.to_string() << " = " << value.dump());
      const Run run = runStrad("compare " + pair, dir);
      requireOneErrorLine(run, 2);
      CHECK(run.err.find("new.json:" + pointer.to_string() + ": ") != std::string::npos);
      writeJson(other, report);
      writeJson(base, bad);  // the same in BASE
      const Run asBase = runStrad("compare " + pair, dir);
      requireOneErrorLine(asBase, 2);
      CHECK(asBase.err.find("base.json:" + pointer.to_string() + ": ") != std::string::npos);
      writeJson(base, report);
    }
    json oneFrameShort = report;
    oneFrameShort["objects"][1]["radiosity"].erase(1);
    writeJson(other, oneFrameShort);
    const Run run = runStrad("compare " + pair, dir);
    requireOneErrorLine(run, 2);
    CHECK(run.err.find("new.json:/objects/1/radiosity: expected 2 frames") != std::string::npos);
  }
  SECTION("a bench report against a solve report") {
    writeJson(other, syntheticBenchReport(0.01));
    requireOneErrorLine(runStrad("compare " + pair, dir), 2);
  }
}

TEST_CASE("strad compare of bench reports checks the error growth", "[cli]") {
  TempDir dir;
  const fs::path base = dir / "base.json", other = dir / "new.json";
  writeJson(base, syntheticBenchReport(0.01));
  const std::string pair = "'" + base.string() + "' '" + other.string() + "'";
  writeJson(other, syntheticBenchReport(0.014));
  CHECK(runStrad("compare " + pair, dir).exitCode == 0);
  writeJson(other, syntheticBenchReport(0.03));
  CHECK(runStrad("compare " + pair, dir).exitCode == 1);
  CHECK(runStrad("compare " + pair + " --max-error-growth 3", dir).exitCode == 0);
  json negative = syntheticBenchReport(0.01);
  negative["comparison"]["speedup"] = -2;
  writeJson(other, negative);
  const Run run = runStrad("compare " + pair, dir);
  requireOneErrorLine(run, 2);
  CHECK(run.err.find("new.json:/comparison/speedup: must not be negative") != std::string::npos);
  json slower = syntheticBenchReport(0.01);
  slower["spacetime"]["timing"]["total_s"] = 3.0;
  writeJson(other, slower);
  CHECK(runStrad("compare " + pair, dir).exitCode == 1);
}

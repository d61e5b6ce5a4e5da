// strad-report/1 in-process: what a report holds, atomic writing, reading back, and the relative
// RMS radiosity difference against hand-computed values.

#include "solver/report/report.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "solver/report/resource_usage.h"
#include "solver/util/error.h"
#include "tests/sample_report.h"
#include "tests/support.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace strad;

namespace {

using test::readFile;
using test::sampleContext;
using test::sampleScene;
using test::sampleSolution;

std::vector<fs::path> entries(const fs::path& directory) {
  std::vector<fs::path> names;
  for (const auto& entry : fs::directory_iterator(directory))
    names.push_back(entry.path().filename());
  return names;
}

}  // namespace

TEST_CASE("a solve report holds every key SPEC section 3 requires, from the Solution", "[report]") {
  const json report = makeSolveReport(sampleSolution(), sampleScene(), sampleContext());
  CHECK(report["format"] == "strad-report/1");
  CHECK(report["scene"] == "sample");
  CHECK(report["scene_hash"] == "0123abcd");
  CHECK(report["scene_path"] == "scenes/sample.json");
  CHECK(report["mode"] == "static");
  CHECK(report["frames"] == 2);
  CHECK(report["settings"]["eps"] == 0.05);
  CHECK(report["settings"]["min_area"] == 0.004);
  CHECK(report["settings"]["oracle"] == "bf");
  CHECK(report["settings"]["threads"] == 1);
  for (const char* key : {"tolerance", "max_iterations", "rays_per_link", "quadrature_order"})
    CHECK(report["settings"].contains(key));
  CHECK(report["timing"]["total_s"] == 1.5);
  CHECK(report["timing"]["gather_s"] == 0.25);
  CHECK(report["timing"]["refine_overhead_s"] == 0.125);
  for (const char* key : {"refine_s", "visibility_s", "form_factor_s", "push_pull_s"})
    CHECK(report["timing"][key] == 0.0);
  CHECK(report["memory"]["peak_rss_bytes"] == 1 << 24);
  CHECK(report["memory"]["hierarchy_bytes"] == 4096);
  CHECK(report["counts"]["elements"] == 42);
  CHECK(report["counts"]["links"] == 420);
  CHECK(report["counts"]["space_splits"] == 0);
  CHECK(report["counts"]["time_splits"] == 3);
  for (const char* key : {"pushdowns", "rays", "form_factors", "iterations"})
    CHECK(report["counts"].contains(key));
  REQUIRE(report["objects"].size() == 2);
  CHECK(report["objects"][0]["name"] == "floor");
  CHECK(report["objects"][0]["area"] == 2.0);
  REQUIRE(report["objects"][0]["radiosity"].size() == 2);
  CHECK(report["objects"][0]["radiosity"][1][2].get<double>() == Approx(0.6));
  CHECK(report["run"]["git_commit"] == "unknown");
  CHECK(report["run"]["machine"]["hostname"] == "host");
  CHECK(report["run"]["date"] == "2024-01-01T00:00:00Z");
}

TEST_CASE("a report written to a file reads back equal, leaving no temporary file", "[report]") {
  const test::TempDir dir;
  const fs::path path = dir / "r.json";
  const json report = makeSolveReport(sampleSolution(), sampleScene(), sampleContext());
  writeReport(report, path.string());
  CHECK(entries(dir.path()) == std::vector<fs::path>{"r.json"});
  CHECK(JsonDocument(path, kReportFormat).json() == report);
  // Overwriting replaces the file whole.
  json changed = report;
  changed["scene"] = "changed";
  writeReport(changed, path.string());
  const JsonDocument back(path, kReportFormat);
  CHECK(back.json()["scene"] == "changed");
  CHECK(entries(dir.path()).size() == 1);
  // The solution reads back as it was written.
  const Solution solution = readSolution(back.root());
  const Solution sample = sampleSolution();
  CHECK(solution.mode == sample.mode);
  CHECK(solution.settings.eps == sample.settings.eps);
  CHECK(solution.settings.oracle == sample.settings.oracle);
  CHECK(solution.timing.gather_s == sample.timing.gather_s);
  CHECK(solution.timing.refineOverhead_s == sample.timing.refineOverhead_s);
  CHECK(solution.counts.timeSplits == sample.counts.timeSplits);
  CHECK(solution.peakRssSource == sample.peakRssSource);
  REQUIRE(solution.objects.size() == 2);
  CHECK(solution.objects[1].name == "lamp");
  CHECK(solution.objects[1].perFrame[1].x == 1.0f);
}

TEST_CASE("the windows a memory cap chose read back, and must cover the frames in order",
          "[report]") {
  Solution solution = sampleSolution();
  CHECK_FALSE(makeSolveReport(solution, sampleScene(), sampleContext()).contains("windows"));
  solution.cappedWindows = {{0, 1}, {1, 2}};
  const json report = makeSolveReport(solution, sampleScene(), sampleContext());
  CHECK(report["windows"] == json::parse("[[0, 1], [1, 2]]"));
  const std::string file = "r.json";
  const Solution back = readSolution(JsonCursor(report, file));
  REQUIRE(back.cappedWindows.size() == 2);
  CHECK(back.cappedWindows[1].begin == 1);
  CHECK(back.cappedWindows[1].end == 2);
  for (const char* bad : {"[[0, 1]]", "[[0, 1], [2, 2]]", "[[1, 2]]", "[[0, 3]]", "[]", "[[0]]"}) {
    json edited = report;
    edited["windows"] = json::parse(bad);
    INFO(bad);
    try {
      readSolution(JsonCursor(edited, file));
      FAIL("read");
    } catch (const InputError& e) {
      CHECK(e.where().rfind("r.json:/windows", 0) == 0);
    }
  }
}

TEST_CASE("a failed write throws InputError and leaves an existing report untouched", "[report]") {
  const test::TempDir dir;
  const fs::path path = dir / "r.json";
  const json report = makeSolveReport(sampleSolution(), sampleScene(), sampleContext());
  writeReport(report, path.string());
  const std::string before = readFile(path);

  SECTION("the destination is a directory") {
    const fs::path directory = dir / "d";
    fs::create_directories(directory / "inside");
    try {
      writeReport(report, directory.string());
      FAIL("no exception");
    } catch (const InputError& e) {
      CHECK(e.where() == directory.string());
    }
    CHECK(entries(dir.path()).size() == 2);  // r.json and d, no temporary file
    CHECK_THROWS_AS(checkReportDestination(directory.string()), InputError);
  }
  SECTION("the directory does not exist") {
    const fs::path missing = dir / "no" / "r.json";
    CHECK_THROWS_AS(writeReport(report, missing.string()), InputError);
    CHECK_THROWS_AS(checkReportDestination(missing.string()), InputError);
    CHECK_FALSE(fs::exists(dir / "no"));
  }
  CHECK(readFile(path) == before);
  CHECK_NOTHROW(checkReportDestination(path.string()));
  CHECK_NOTHROW(checkReportDestination("-"));
}

TEST_CASE("a report document refuses what is not a strad-report/1", "[report]") {
  const test::TempDir dir;
  const fs::path path = dir / "r.json";
  const auto whereOf = [&]() -> std::string {
    try {
      const JsonDocument document(path, kReportFormat);
    } catch (const InputError& e) {
      return e.where();
    }
    return "no error";
  };
  CHECK(whereOf() == path.string());  // missing
  std::ofstream(path) << "{\"format\": ";
  CHECK(whereOf() == path.string() + ":/format");  // where a value was due
  std::ofstream(path) << "[1, 2]";
  CHECK(whereOf() == path.string());
  std::ofstream(path) << "{\"frames\": 1}";
  CHECK(whereOf() == path.string() + ":/format");
  std::ofstream(path) << "{\"format\": \"strad-report/2\"}";
  CHECK(whereOf() == path.string() + ":/format");
  std::ofstream(path) << "{\"format\": \"strad-report/1\"}";
  CHECK(whereOf() == "no error");
  std::ofstream(path) << "{\"format\": \"strad-report/1\", \"format\": \"strad-report/1\"}";
  CHECK(whereOf() == path.string() + ":/format");  // a duplicate key
}

TEST_CASE("the difference of object means, area-weighted, per frame", "[report]") {
  const std::vector<ObjectRadiosity> reference = {{"a", 1.0, {Rgb(1, 0, 0), Rgb(2, 0, 0)}},
                                                  {"b", 3.0, {Rgb(0, 1, 0), Rgb(0, 0, 0)}}};
  CHECK(objectDifference(reference, reference).max == 0.0);

  std::vector<ObjectRadiosity> other = reference;
  other[0].perFrame[0].x += 0.5f;  // frame 0: sqrt(1 * 0.25 / (1 * 1 + 3 * 1)) = 0.25
  other[1].perFrame[1].z = 1.0f;   // frame 1: sqrt(3 * 1 / (1 * 4)) = sqrt(0.75)
  const RadiosityDifference d = objectDifference(reference, other);
  REQUIRE(d.perFrame.size() == 2);
  CHECK(d.perFrame[0] == Approx(0.25));
  CHECK(d.perFrame[1] == Approx(std::sqrt(0.75)));
  CHECK(d.max == Approx(std::sqrt(0.75)));
  CHECK(d.mean == Approx((0.25 + std::sqrt(0.75)) / 2));

  const std::vector<ObjectRadiosity> black = {{"a", 1.0, {Rgb(0)}}};
  CHECK(objectDifference(black, black).max == 0.0);
  CHECK(objectDifference(black, {{"a", 1.0, {Rgb(1)}}}).max == 1.0);  // all error, not infinite

  other[1].name = "c";
  CHECK_THROWS_AS(objectDifference(reference, other), std::invalid_argument);
  CHECK_THROWS_AS(objectDifference(reference, black), std::invalid_argument);
}

TEST_CASE("a bench report holds both solutions and their comparison", "[report]") {
  Solution staticSolution = sampleSolution();
  Solution spacetimeSolution = sampleSolution();
  spacetimeSolution.mode = Mode::SpaceTime;
  spacetimeSolution.timing.total_s = 0.5;
  spacetimeSolution.peakRssBytes = 1 << 23;
  spacetimeSolution.objects[1].perFrame[0] = Rgb(1.1f);
  const RadiosityDifference difference =
      objectDifference(staticSolution.objects, spacetimeSolution.objects);
  const json bench = makeBenchReport(staticSolution, spacetimeSolution, difference, difference,
                                     sampleScene(), sampleContext());
  CHECK(bench["format"] == "strad-report/1");
  CHECK_FALSE(bench["static"].contains("format"));
  CHECK(bench["static"]["mode"] == "static");
  CHECK(bench["spacetime"]["mode"] == "spacetime");
  CHECK(bench["comparison"]["speedup"].get<double>() == Approx(3.0));
  CHECK(bench["comparison"]["memory_ratio"].get<double>() == Approx(0.5));
  // Frame 0: only the lamp (area 0.5, radiosity 1) changes, by 0.1 in each channel.
  const double squaredReference = 2.0 * (0.01 + 0.04 + 0.09) + 0.5 * 3.0;
  const double frame0 = std::sqrt(0.5 * 3 * 0.01 / squaredReference);
  CHECK(bench["comparison"]["error"]["max_rel_rms"].get<double>() == Approx(frame0).epsilon(1e-4));
  CHECK(bench["comparison"]["error"]["mean_rel_rms"].get<double>() ==
        Approx(frame0 / 2).epsilon(1e-4));
}

TEST_CASE("ratios with nothing to divide by are 0 beside the 0 they divide by, never null",
          "[report]") {
  Solution staticSolution = sampleSolution(), spacetimeSolution = sampleSolution();
  spacetimeSolution.timing.total_s = 0;
  staticSolution.peakRssBytes = 0;  // "unavailable"
  staticSolution.hierarchyBytes = 0;
  const RadiosityDifference none = RadiosityDifference::of({0, 0});
  const json bench = makeBenchReport(staticSolution, spacetimeSolution, none, none, sampleScene(),
                                     sampleContext());
  for (const char* ratio : {"speedup", "memory_ratio", "hierarchy_ratio"}) {
    INFO(ratio);
    CHECK(bench["comparison"][ratio] == 0.0);
  }
  CHECK(bench["spacetime"]["timing"]["total_s"] == 0.0);
  CHECK(bench["static"]["memory"]["peak_rss_bytes"] == 0);
  CHECK(bench.dump().find("null") == std::string::npos);
}

TEST_CASE("a report with a number that is not finite is a bug, and is not written", "[report]") {
  const test::TempDir dir;
  json report = makeSolveReport(sampleSolution(), sampleScene(), sampleContext());
  report["objects"][0]["radiosity"][1][2] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(writeReport(report, (dir / "r.json").string()),
                    "the report would hold inf at /objects/0/radiosity/1/2");
  report["objects"][0]["radiosity"][1][2] = std::nan("");
  CHECK_THROWS_AS(writeReport(report, "-"), std::logic_error);
  CHECK(entries(dir.path()).empty());
}

TEST_CASE("peak RSS is measured and names its source", "[report]") {
  const PeakRss peak = peakResidentSetSize();
  CHECK(peak.bytes > 1 << 20);
  CHECK((peak.source == "VmHWM" || peak.source == "ru_maxrss"));
}

// Round trips of strad-reference/1 and strad-sweep/1 through their writers and validating
// readers, the equal-error levels of a sweep, and the reference's convergence estimate.
#include "solver/report/sweep_report.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "solver/analysis/work_model.h"
#include "solver/report/reference_report.h"
#include "solver/scene/placement.h"
#include "tests/sample_report.h"
#include "tests/support.h"

using namespace strad;

namespace {

// A reference of blocker-passing at frames 0 and 2, with values chosen by hand.
Reference handMadeReference(const Scene& scene) {
  Reference r;
  r.scene = scene.name;
  r.sceneHash = scene.contentHash;
  r.animationFrames = scene.animation.frames;
  // Settings as a solve records them, the smallest area resolved for the scene.
  r.settings.eps = 0.0001;
  r.settings.minArea = 0.0005;
  r.settings.timeBasis = r.coarserSettings.timeBasis = r.coarsestSettings.timeBasis =
      TimeBasis::Constant;
  r.gridSpacing = 0.5;
  r.coarserSettings.eps = 0.0002;
  r.coarserSettings.minArea = 0.001;
  r.coarsestSettings.eps = 0.0004;
  r.coarsestSettings.minArea = 0.002;
  r.samples.frames = {0, 2};
  const size_t points = EvaluationGrid::withSpacing(scene, r.gridSpacing).points().size();
  for (int k = 0; k < 2; ++k) {
    std::vector<Rgb> values;
    for (size_t i = 0; i < points; ++i) values.push_back(Rgb(0.1f * float(i), 1.0f / 3, float(k)));
    r.samples.radiosity.push_back(values);
    r.samples.smooth.push_back(values);
  }
  r.selfError = RadiosityDifference::of({0.01, 0.02});
  r.smoothSelfError = RadiosityDifference::of({0.005, 0.01});
  r.coarsestError = RadiosityDifference::of({0.02, 0.04});
  r.solveSeconds = 12.5;
  return r;
}

// A run of blocker-passing, at the default settings as a solve of it resolves them but eps and
// the time basis (constant: the runs' variant is the oracle's name).
SweepRun run(Mode mode, double eps, double seconds, double error) {
  SweepRun r;
  r.solution.mode = mode;
  const Scene scene = test::analyticScene("blocker-passing");
  r.solution.settings = resolveSettings(SolverSettings{}, mode, Placement(scene));
  r.solution.settings.eps = eps;
  r.solution.settings.timeBasis = TimeBasis::Constant;
  r.solution.settings.threads = 1;
  r.solution.timing.total_s = seconds;
  r.solution.counts.elements = 100;
  r.solution.counts.links = 500;
  r.solution.counts.rays = 1000;
  r.solution.counts.formFactors = 250;
  r.solution.peakRssBytes = 1 << 20;
  r.solution.peakRssSource = "VmHWM";
  r.accuracy.error = RadiosityDifference::of({error / 2, error});
  r.accuracy.smoothError = RadiosityDifference::of({error / 3, error / 2});
  r.accuracy.flicker = error / 4;
  return r;
}

}  // namespace

TEST_CASE("a reference reads back as written", "[reference-report]") {
  test::TempDir dir;
  const Scene scene = test::analyticScene("blocker-passing");
  const Reference written = handMadeReference(scene);
  const auto path = dir / "reference.json";
  writeReport(referenceToJson(written, test::sampleContext()), path.string());
  const Reference read = readReference(JsonDocument(path, kReferenceFormat), scene);
  CHECK(read.sceneHash == written.sceneHash);
  CHECK(read.settings.eps == written.settings.eps);
  CHECK(read.coarserSettings.eps == written.coarserSettings.eps);
  CHECK(read.coarsestSettings.eps == written.coarsestSettings.eps);
  CHECK(read.samples.frames == written.samples.frames);
  CHECK(read.samples.radiosity == written.samples.radiosity);  // floats exactly
  CHECK(read.samples.smooth == written.samples.smooth);
  CHECK(read.selfError.perFrame == written.selfError.perFrame);
  CHECK(read.coarsestError.max == written.coarsestError.max);
  CHECK(read.solveSeconds == written.solveSeconds);
  CHECK(read.gridSpacing == written.gridSpacing);
}

TEST_CASE("a sweep reads back as written, with its fronts and levels", "[reference-report]") {
  test::TempDir dir;
  const Scene scene = test::analyticScene("blocker-passing");
  const Reference reference = handMadeReference(scene);
  // Static t = 2 / e and space-time t = 0.5 / e: 4x at every error both reach; the default
  // static run (eps 0.001) is at 10 %. The last space-time run is dominated.
  const std::vector<SweepRun> runs = {
      run(Mode::FrameByFrame, 0.001, 20, 0.1),  run(Mode::FrameByFrame, 0.0005, 40, 0.05),
      run(Mode::FrameByFrame, 0.002, 10, 0.2),  run(Mode::SpaceTime, 0.001, 5, 0.1),
      run(Mode::SpaceTime, 0.0005, 12.5, 0.04), run(Mode::SpaceTime, 0.0002, 13, 0.3)};
  const auto path = dir / "sweep.json";
  writeReport(makeSweepReport(runs, referenceSummaryToJson(reference, "ref.json"),
                              {0.05, 0.07, 0.15}, scene, test::sampleContext()),
              path.string());
  const JsonDocument document(path, kSweepFormat);
  const SweepReport read = readSweepReport(document);
  CHECK(read.sceneHash == scene.contentHash);
  CHECK(read.referenceSelfError == reference.selfErrorMax());
  REQUIRE(read.runs.size() == runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    CHECK(read.runs[i].solution.mode == runs[i].solution.mode);
    CHECK(resultSettingsKey(read.runs[i].solution.settings) ==
          resultSettingsKey(runs[i].solution.settings));
    CHECK(read.runs[i].solution.timing.total_s == runs[i].solution.timing.total_s);
    CHECK(read.runs[i].accuracy.error.perFrame == runs[i].accuracy.error.perFrame);
    CHECK(read.runs[i].accuracy.flicker == runs[i].accuracy.flicker);
  }
  REQUIRE(read.levels.size() == 4);
  CHECK(read.levels[0].level == "static default");
  CHECK(read.levels[0].speedup.error == 0.1);
  CHECK(*read.levels[0].speedup.speedup() == Approx(4));
  CHECK(*read.levels[1].speedup.speedup() == Approx(4));
  CHECK(*read.levels[2].speedup.baselineSeconds == Approx(2 / 0.07));
  CHECK(read.levels[3].speedup.candidateAtMost == 5);
  const nlohmann::json& json = document.json();
  CHECK(json["default_runs"]["static"] == 0);
  // blocker-passing moves: space-time's defaults are its own eps under the linear basis, which
  // none of these runs has.
  CHECK(!json["default_runs"].contains("spacetime"));
  CHECK(json["fronts"][1]["runs"] == nlohmann::json::array({3, 4}));
  // At 15 % every space-time run is better: its time there is at most its fastest run's 5 s,
  // so the speedup is at least (2 / 0.15) / 5 (the true one, 4x, is above).
  const nlohmann::json& bounded = json["equal_error_speedup"][3];
  CHECK(bounded["unreached"] == nlohmann::json::array({"spacetime"}));
  CHECK(bounded["spacetime_at_most_s"] == 5);
  CHECK(bounded["speedup_at_least"].get<double>() == Approx(2 / 0.15 / 5));
}

TEST_CASE("each space-time oracle's equal-error speedup is read off its own front",
          "[reference-report]") {
  const Scene scene = test::analyticScene("blocker-passing");
  // Static t = 2 / e; oracle "a" t = 0.5 / e (4x), oracle "b" t = 1 / e (2x).
  std::vector<SweepRun> runs = {
      run(Mode::FrameByFrame, 0.001, 20, 0.1), run(Mode::FrameByFrame, 0.0005, 40, 0.05),
      run(Mode::SpaceTime, 0.001, 5, 0.1),     run(Mode::SpaceTime, 0.0005, 10, 0.05),
      run(Mode::SpaceTime, 0.001, 10, 0.1),    run(Mode::SpaceTime, 0.0005, 20, 0.05)};
  for (size_t i = 2; i < runs.size(); ++i) runs[i].solution.settings.oracle = i < 4 ? "a" : "b";
  const nlohmann::json reference = referenceSummaryToJson(handMadeReference(scene), "ref.json");
  const nlohmann::json sweep =
      makeSweepReport(runs, reference, {0.07}, scene, test::sampleContext());
  const nlohmann::json& byOracle = sweep["equal_error_speedup_by_oracle"];
  REQUIRE(byOracle.size() == 2);
  for (const auto& [oracle, speedup] : {std::pair{"a", 4.0}, std::pair{"b", 2.0}}) {
    INFO("oracle " << oracle);
    REQUIRE(byOracle[oracle].size() == 2);  // the static default run's 10 % and 7 %
    for (const nlohmann::json& level : byOracle[oracle])
      CHECK(level["speedup"].get<double>() == Approx(speedup));
  }
  // The combined front is oracle a's, which dominates.
  CHECK(sweep["equal_error_speedup"][1]["speedup"].get<double>() == Approx(4));
  CHECK(sweep["equal_error_speedup"][1]["spacetime_oracle"] == "a");
  CHECK_FALSE(byOracle["a"][1].contains("spacetime_oracle"));
}

TEST_CASE("the equal-work speedup is read off fronts of modelled work, not of time",
          "[reference-report]") {
  const Scene scene = test::analyticScene("blocker-passing");
  // Times as above, 4x at every error; form factors (the runs' only work) make static's work
  // 2e5 / e samples at its unit cost and space-time's 2.5e4 / e at its own.
  std::vector<SweepRun> runs = {
      run(Mode::FrameByFrame, 0.001, 20, 0.1), run(Mode::FrameByFrame, 0.0005, 40, 0.05),
      run(Mode::SpaceTime, 0.001, 5, 0.1), run(Mode::SpaceTime, 0.0005, 10, 0.05)};
  const uint64_t samples[] = {2000000, 4000000, 250000, 500000};
  for (size_t i = 0; i < runs.size(); ++i) {
    runs[i].solution.counts.rays = 0;
    runs[i].solution.counts.formFactors = samples[i];
  }
  const double staticSample = unitCosts(Mode::FrameByFrame).formFactor_s,
               spacetimeSample = unitCosts(Mode::SpaceTime).formFactor_s;
  const nlohmann::json reference = referenceSummaryToJson(handMadeReference(scene), "ref.json");
  const nlohmann::json sweep =
      makeSweepReport(runs, reference, {0.07}, scene, test::sampleContext());
  const nlohmann::json& work = sweep["equal_work_speedup"];
  REQUIRE(work.size() == 2);  // the static default run's 10 % and 7 %
  CHECK(work[0]["error"] == 0.1);
  CHECK(work[0]["static_s"].get<double>() == Approx(2e6 * staticSample));
  for (const nlohmann::json& level : work)
    CHECK(level["speedup"].get<double>() == Approx(8 * staticSample / spacetimeSample));
  for (const nlohmann::json& level : sweep["equal_error_speedup"])
    CHECK(level["speedup"].get<double>() == Approx(4));
  CHECK(sweep["runs"][2]["work"]["modelled_s"].get<double>() == Approx(2.5e5 * spacetimeSample));
}

TEST_CASE("the reference's error is recovered from a synthetic convergence study",
          "[reference-report]") {
  // Errors e f^p and e f^2p, independent of the reference's e: the differences are their
  // quadrature sums with e.
  for (double p : {0.5, 0.93, 2.0}) {
    const double e = 0.02, f = 2;
    const double d1 = e * std::sqrt(std::pow(f, 2 * p) + 1);
    const double d2 = e * std::sqrt(std::pow(f, 4 * p) + 1);
    const auto estimate = estimateFromConvergence(d1, d2, f);
    REQUIRE(estimate);
    CHECK(estimate->order == Approx(p));
    CHECK(estimate->error == Approx(e));
  }
  CHECK_FALSE(estimateFromConvergence(0.05, 0.04, 2));
}

TEST_CASE("strad compare of sweeps: exit 1 when a speedup drops or an error grows",
          "[reference-report]") {
  test::TempDir dir;
  const Scene scene = test::analyticScene("blocker-passing");
  const nlohmann::json reference =
      referenceSummaryToJson(handMadeReference(scene), "reference.json");
  const auto sweepWith = [&](double spacetimeSeconds, double staticError) {
    const std::vector<SweepRun> runs = {run(Mode::FrameByFrame, 0.001, 20, staticError),
                                        run(Mode::FrameByFrame, 0.0005, 40, 0.05),
                                        run(Mode::SpaceTime, 0.001, spacetimeSeconds, 0.1),
                                        run(Mode::SpaceTime, 0.0005, 12.5, 0.04)};
    return makeSweepReport(runs, reference, {0.05}, scene, test::sampleContext());
  };
  const auto base = dir / "base.json", current = dir / "new.json";
  writeReport(sweepWith(5, 0.1), base.string());
  const auto compare = [&](const nlohmann::json& report, const std::string& flags = "") {
    writeReport(report, current.string());
    return test::runStrad("compare '" + base.string() + "' '" + current.string() + "'" + flags,
                          dir);
  };
  CHECK(compare(sweepWith(5, 0.1)).exitCode == 0);
  // Space-time 10 % slower: within the default limit on the speedup.
  CHECK(compare(sweepWith(5.5, 0.1)).exitCode == 0);
  const test::Run slower = compare(sweepWith(10, 0.1));
  CHECK(slower.exitCode == 1);
  CHECK(slower.out.find("REGRESSION") != std::string::npos);
  CHECK(compare(sweepWith(10, 0.1), " --max-speedup-drop 2.5").exitCode == 0);
  // Times are not checked machine-independently; a run's work is.
  CHECK(compare(sweepWith(10, 0.1), " --machine-independent").exitCode == 0);
  nlohmann::json moreWork = sweepWith(5, 0.1);
  moreWork["runs"][2]["counts"]["rays"] = 2000;
  const test::Run work = compare(moreWork, " --machine-independent");
  CHECK(work.exitCode == 1);
  CHECK(work.out.find("counts.rays") != std::string::npos);
  // The equal-work speedup is a machine's figure no more: a drop beyond the limit regresses
  // machine-independently. Each run's form factors follow its time here, so the work's fronts
  // bracket what the times' do; then space-time's runs do 10x the form factors.
  const auto workSweep = [&](uint64_t spacetimeFactor) {
    std::vector<SweepRun> runs = {
        run(Mode::FrameByFrame, 0.001, 20, 0.1), run(Mode::FrameByFrame, 0.0005, 40, 0.05),
        run(Mode::SpaceTime, 0.001, 5, 0.1), run(Mode::SpaceTime, 0.0005, 12.5, 0.04)};
    for (SweepRun& r : runs)
      r.solution.counts.formFactors = uint64_t(r.solution.timing.total_s * 1e4) *
                                      (r.solution.mode == Mode::SpaceTime ? spacetimeFactor : 1);
    return makeSweepReport(runs, reference, {0.05}, scene, test::sampleContext());
  };
  writeReport(workSweep(1), base.string());
  CHECK(compare(workSweep(1), " --machine-independent").exitCode == 0);
  const test::Run workSpeedup = compare(workSweep(10), " --machine-independent");
  CHECK(workSpeedup.exitCode == 1);
  const size_t line = workSpeedup.out.find("work speedup at static default");
  REQUIRE(line != std::string::npos);
  CHECK(workSpeedup.out.substr(line, workSpeedup.out.find('\n', line) - line).find("REGRESSION") !=
        std::string::npos);
  writeReport(sweepWith(5, 0.1), base.string());
  // The static default run's error 5 % larger at the same settings.
  CHECK(compare(sweepWith(5, 0.105)).exitCode == 1);
  CHECK(compare(sweepWith(5, 0.105), " --max-run-error-growth 1.1").exitCode == 0);
  nlohmann::json otherReference = sweepWith(5, 0.1);
  otherReference["reference"]["settings"]["eps"] = 0.001;
  const test::Run other = compare(otherReference);
  CHECK(other.exitCode == 2);
  CHECK(other.err.find(current.string() + ":/reference") != std::string::npos);
  // A sweep against a solve report is not comparable.
  writeReport(makeSolveReport(test::sampleSolution(), scene, test::sampleContext()),
              current.string());
  CHECK(
      test::runStrad("compare '" + base.string() + "' '" + current.string() + "'", dir).exitCode ==
      2);
}

#include "solver/report/report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <ostream>
#include <streambuf>

#include "solver/analysis/work_model.h"
#include "solver/report/schema.h"
#include "solver/util/atomic_file.h"
#include "solver/util/error.h"
#include "solver/util/input_file.h"
#include "solver/util/ratio.h"

namespace strad {

nlohmann::json runToJson(const RunInfo& run) {
  return {
      {"strad_version", run.stradVersion},
      {"git_commit", run.gitCommit},
      {"machine", {{"hostname", run.hostname}, {"cpu_model", run.cpuModel}, {"cores", run.cores}}},
      {"date", run.dateUtc}};
}

namespace {

// Throws std::logic_error, a bug in strad (exit 1), at the first number that is not finite,
// which the JSON writer would write as null (SPEC section 4: never where a number belongs).
void requireFiniteNumbers(const nlohmann::json& value, const std::string& pointer = "") {
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    throw std::logic_error("the report would hold " + std::to_string(value.get<double>()) + " at " +
                           pointer);
  if (value.is_object())
    for (const auto& [key, member] : value.items())
      requireFiniteNumbers(member, pointer + "/" + key);
  if (value.is_array())
    for (size_t i = 0; i < value.size(); ++i)
      requireFiniteNumbers(value[i], pointer + "/" + std::to_string(i));
}

// An output stream's buffer that hands its text on in chunks of 64 KiB: a report is written as it
// is serialised, never held whole as text (at 3,000 frames the text of a solve report is 22 MB,
// grown by doubling). What the sink throws reaches the writer (the stream rethrows on badbit).
class ChunkedSink final : public std::streambuf {
 public:
  explicit ChunkedSink(std::function<void(std::string_view)> sink) : sink_(std::move(sink)) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  void drain() {
    sink_({pbase(), size_t(pptr() - pbase())});
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }

 protected:
  int_type overflow(int_type c) override {
    drain();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override {
    drain();
    return 0;
  }

 private:
  std::function<void(std::string_view)> sink_;
  std::array<char, 1 << 16> buffer_;
};

// Serialises `report` into `sink` as dump(indent) would, with a final newline.
void streamReport(const nlohmann::json& report, int indent,
                  const std::function<void(std::string_view)>& sink) {
  ChunkedSink buffer(sink);
  std::ostream out(&buffer);
  out.exceptions(std::ios::badbit);
  // nlohmann's stream output indents by the stream's width, and writes one line at width 0.
  out.width(std::max(indent, 0));
  out << report << '\n';
  buffer.drain();
}

}  // namespace

nlohmann::json solutionToJson(const Solution& solution, const Scene& scene) {
  nlohmann::json j = {{"scene", scene.name},
                      {"mode", modeName(solution.mode)},
                      {"frames", solution.frames},
                      {"settings", solution.settings},
                      {"timing", timingToJson(solution)},
                      {"memory", memoryToJson(solution)},
                      {"counts", solution.counts},
                      {"work", workToJson(solution.counts, solution.mode)},
                      {"converged", solution.converged},
                      {"precision_limited", solution.precisionLimited},
                      {"last_change", solution.lastChange},
                      {"objects", solution.objects}};
  if (solution.settings.given) j["default_settings"] = defaultSettingKeys(solution.settings);
  if (!solution.cappedWindows.empty()) {
    nlohmann::json windows = nlohmann::json::array();
    for (const FrameWindow& w : solution.cappedWindows) windows.push_back({w.begin, w.end});
    j["windows"] = std::move(windows);
  }
  return j;
}

namespace {

// [[begin, end], ...]: consecutive windows of at least a frame from 0 to `frames`.
std::vector<FrameWindow> readCappedWindows(const JsonCursor& c, int frames) {
  std::vector<FrameWindow> windows;
  for (const JsonCursor& w : c.elements()) {
    const std::vector<JsonCursor> ends = w.elements(2, "frames (begin, end)");
    const FrameWindow window{ends[0].integer(), ends[1].integer()};
    const int expected = windows.empty() ? 0 : windows.back().end;
    if (window.begin != expected || window.end <= window.begin || window.end > frames)
      w.fail("must begin at frame " + std::to_string(expected) + " and end after it, by frame " +
             std::to_string(frames));
    windows.push_back(window);
  }
  if (windows.empty() || windows.back().end != frames)
    c.fail("the windows must cover the " + std::to_string(frames) + " frames");
  return windows;
}

}  // namespace

Solution readSolution(const JsonCursor& c) {
  Solution solution;
  // A lifetimes report is a frame-by-frame solve's.
  solution.mode = c["mode"].string() == "lifetimes" ? Mode::FrameByFrame : readMode(c["mode"]);
  solution.frames = c["frames"].integer();
  if (solution.frames < 1) c["frames"].fail("must be at least 1");
  solution.settings = readSettings(c["settings"]);
  if (const auto defaults = c.find("default_settings"))
    solution.settings.given = givenSettingKeys(*defaults);
  readTiming(c["timing"], solution);
  readMemory(c["memory"], solution);
  solution.counts = readCounts(c["counts"]);
  solution.converged = c["converged"].boolean();
  // Absent from reports written before it was recorded.
  if (const auto limited = c.find("precision_limited"))
    solution.precisionLimited = limited->boolean();
  solution.lastChange = c["last_change"].number();
  solution.objects = readObjects(c["objects"], solution.frames);
  if (const auto windows = c.find("windows"))
    solution.cappedWindows = readCappedWindows(*windows, solution.frames);
  return solution;
}

uint64_t estimatedObjectRadiosityBytes(const Scene& scene, int solutions) {
  // Per object and frame: a Solution's Rgb; the frame's JSON array of 3 numbers (the array's
  // value and vector, 4 numbers' room). The text is streamed (writeReport), never held.
  constexpr uint64_t kSolutionBytes = sizeof(Rgb), kDocumentBytes = 16 + 40 + 4 * 16 + 40;
  const uint64_t objectFrames = uint64_t(scene.objects.size()) * uint64_t(scene.animation.frames);
  const uint64_t reported = uint64_t(std::max(solutions, 0));
  return objectFrames *
         (std::max<uint64_t>(reported, 1) * kSolutionBytes + reported * kDocumentBytes);
}

nlohmann::json makeSolveReport(const Solution& solution, const Scene& scene,
                               const ReportContext& context) {
  nlohmann::json report = solutionToJson(solution, scene);
  report["format"] = kReportFormat;
  report["scene_hash"] = scene.contentHash;
  report["scene_path"] = context.scenePath;
  report["run"] = runToJson(context.run);
  return report;
}

nlohmann::json makeBenchReport(const Solution& staticSolution, const Solution& spacetimeSolution,
                               const RadiosityDifference& surfaceError,
                               const RadiosityDifference& reflectorError, const Scene& scene,
                               const ReportContext& context) {
  return {
      {"format", kReportFormat},
      {"scene", scene.name},
      {"mode", "bench"},
      {"frames", staticSolution.frames},
      {"scene_hash", scene.contentHash},
      {"scene_path", context.scenePath},
      {"static", solutionToJson(staticSolution, scene)},
      {"spacetime", solutionToJson(spacetimeSolution, scene)},
      {"comparison",
       {{"speedup", ratioOrZero(staticSolution.timing.total_s, spacetimeSolution.timing.total_s)},
        // The same ratio of modelled work, which the machine's load does not move.
        {"work_speedup",
         ratioOrZero(modelledWork(staticSolution.counts, Mode::FrameByFrame).total_s(),
                     modelledWork(spacetimeSolution.counts, Mode::SpaceTime).total_s())},
        // The two modes' settings differ only where a mode has its own default (eps).
        {"same_settings", staticSolution.settings.eps == spacetimeSolution.settings.eps},
        {"memory_ratio",
         ratioOrZero(double(spacetimeSolution.peakRssBytes), double(staticSolution.peakRssBytes))},
        {"hierarchy_ratio", ratioOrZero(double(spacetimeSolution.hierarchyBytes),
                                        double(staticSolution.hierarchyBytes))},
        {"error", nlohmann::json(surfaceError)},
        {"reflector_error", nlohmann::json(reflectorError)},
        {"object_error",
         nlohmann::json(objectDifference(staticSolution.objects, spacetimeSolution.objects))}}},
      {"run", runToJson(context.run)}};
}

void writeReport(const nlohmann::json& report, const std::string& destination, int indent) {
  requireFiniteNumbers(report);
  if (destination == "-") {
    streamReport(report, indent, writeStdout);
    return;
  }
  AtomicFileWriter file(destination);
  streamReport(report, indent, [&file](std::string_view text) { file.write(text); });
  file.commit();
}

void checkReportDestination(const std::string& destination) {
  if (destination != "-") checkWritable(destination);
}

JsonDocument::JsonDocument(const std::filesystem::path& path, const std::string& format,
                           uint64_t maxMemoryBytes)
    : JsonDocument(path, std::vector<std::string>{format}, maxMemoryBytes) {}

JsonDocument::JsonDocument(const std::filesystem::path& path,
                           const std::vector<std::string>& formats, uint64_t maxMemoryBytes)
    : file_(path.string()) {
  json_ = readJsonFile(path, file_, maxMemoryBytes);
  const JsonCursor root = this->root();
  if (!json_.is_object()) root.fail("not a JSON object");
  const std::string& found = root["format"].string();
  std::string expected;
  for (const std::string& format : formats) {
    if (found == format) return;
    expected += (expected.empty() ? "\"" : " or \"") + format + "\"";
  }
  root["format"].fail("is \"" + found + "\"; expected " + expected);
}

}  // namespace strad

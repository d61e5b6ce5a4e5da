// "strad-report/1" JSON reports (SPEC section 3): built from a Solution and its Scene, written
// whole or not at all, and read back through the validating JsonCursor.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/analysis/radiosity_difference.h"
#include "solver/hr/solution.h"
#include "solver/report/run_info.h"
#include "solver/scene/scene.h"
#include "solver/util/json_cursor.h"

namespace strad {

inline constexpr const char* kReportFormat = "strad-report/1";

// What a report says about the run rather than the solution.
struct ReportContext {
  std::string scenePath;
  RunInfo run;
};

// One solution's keys: scene, mode, frames, settings, timing, memory, counts, objects. No
// "format" and no "run": a bench report nests two of these (SPEC section 3).
nlohmann::json solutionToJson(const Solution& solution, const Scene& scene);
// The keys solutionToJson writes, read back.
Solution readSolution(const JsonCursor& c);

// The report's "run" object: version, commit, machine and date.
nlohmann::json runToJson(const RunInfo& run);

// The bytes of `solutions` solutions' per-object radiosity at every frame, as the solver holds
// them (a Solution's 12 bytes an object and frame, held by every solve: at least one) and as a
// report holds them (objects[i].radiosity: the JSON document). A solve report of 100 static
// objects at 65,535 frames peaks at 0.82 GB, which this puts at 1.13 GB.
uint64_t estimatedObjectRadiosityBytes(const Scene& scene, int solutions);

// A complete `strad solve` report: solutionToJson plus format, scene_hash, scene_path and run.
nlohmann::json makeSolveReport(const Solution& solution, const Scene& scene,
                               const ReportContext& context);

// A `strad bench` report: "static" and "spacetime" (solutionToJson each) and "comparison"
// {speedup, memory_ratio, hierarchy_ratio, error, reflector_error, object_error}: the error is
// the difference over all surfaces on the evaluation grid, reflector_error the same over the
// faces that do not emit, object_error that of the objects' mean radiosities.
nlohmann::json makeBenchReport(const Solution& staticSolution, const Solution& spacetimeSolution,
                               const RadiosityDifference& surfaceError,
                               const RadiosityDifference& reflectorError, const Scene& scene,
                               const ReportContext& context);

// Writes `report` to `destination`: stdout when it is "-" (writeStdout), otherwise as an
// AtomicFileWriter, serialised in chunks rather than held whole as text. Throws ResourceError
// when the output has no room, else InputError(destination, reason).
// `indent` as nlohmann's dump: 2 for reports people read, -1 (one line) for bulk data such as a
// reference's radiosities, where indentation would double the file.
void writeReport(const nlohmann::json& report, const std::string& destination, int indent = 2);

// Throws InputError(destination, reason) when the report could obviously not be written there,
// so a long solve is not wasted.
void checkReportDestination(const std::string& destination);

// A JSON file read whole, with its name kept for the cursors into it.
class JsonDocument {
 public:
  // Strict JSON (JsonCursor's parseJson) with "format": `format` (or one of `formats`), read
  // from a regular file (readJsonFile); throws InputError naming the file (and a JSON pointer)
  // otherwise, and ResourceError when the document reaches `maxMemoryBytes` (0: no cap).
  JsonDocument(const std::filesystem::path& path, const std::string& format,
               uint64_t maxMemoryBytes = 0);
  JsonDocument(const std::filesystem::path& path, const std::vector<std::string>& formats,
               uint64_t maxMemoryBytes = 0);
  JsonDocument(const JsonDocument&) = delete;
  JsonDocument& operator=(const JsonDocument&) = delete;

  const std::string& file() const { return file_; }
  const std::string& format() const { return json_["format"].get_ref<const std::string&>(); }
  const nlohmann::json& json() const { return json_; }
  JsonCursor root() const { return JsonCursor(json_, file_); }

 private:
  std::string file_;
  nlohmann::json json_;
};

}  // namespace strad
